#pragma once
// Runs configs/cooks-membrane.yaml (with overrides) through the structure's two phases and the
// load steps; returns the monitor row of the last step and the Newton results per step.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/config/Config.hpp"
#include "core/field/FieldContext.hpp"
#include "structure/StructureFieldFactory.hpp"

namespace fsci::structure::test {

struct CooksResult {
  std::map<std::string, double> row;
  std::vector<core::NewtonResult> newton;
  int equations = 0;
  int symbolic = 0, numeric = 0;  // linear solver analyses and factorizations over the run
};

inline core::FieldContext scene_context(const core::ConfigNode& root, const std::string& dir) {
  core::FieldContext ctx;
  ctx.dimension = root.get_int("dimension");
  ctx.config_dir = dir;
  if (root.has("solver")) ctx.solver = root.child("solver");
  const auto time = root.child("time");
  ctx.t_end = time.get_number("end");
  ctx.dt = time.has("steps") ? ctx.t_end / time.get_int("steps") : time.get_number("dt");
  return ctx;
}

inline CooksResult run_cooks(int cells, const std::string& element, int steps = 10,
                             const std::vector<std::string>& extra = {}) {
  std::vector<std::string> o = {"fields.structure.bodies[0].mesh.cells=" + std::to_string(cells),
                                "fields.structure.bodies[0].mesh.element=" + element,
                                "time.steps=" + std::to_string(steps)};
  o.insert(o.end(), extra.begin(), extra.end());
  const auto cfg = core::Config::load(FSCI_SOURCE_DIR "/configs/cooks-membrane.yaml", o);
  const auto root = cfg.root();
  const auto ctx = scene_context(root, FSCI_SOURCE_DIR "/configs");
  auto field =
      make_structure_field(parse_structure_config(root.child("fields").child("structure"), ctx));
  CooksResult r;
  r.equations = field->num_equations();
  const double dt = ctx.t_end / steps;
  for (int s = 1; s <= steps; ++s) {
    field->prepare_step(s * dt, dt);
    const auto rep = field->solve();
    EXPECT_TRUE(rep.converged) << rep.failure;
    if (!rep.converged) return r;
    r.newton.push_back(field->last_newton());
    field->commit_step();
  }
  field->monitor(r.row);
  r.symbolic = field->linear_solver().stats().symbolic_count;
  r.numeric = field->linear_solver().stats().numeric_count;
  return r;
}

}  // namespace fsci::structure::test

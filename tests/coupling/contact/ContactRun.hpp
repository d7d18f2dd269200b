#pragma once
// A structure-with-contact scene built from YAML text or a config file exactly as `fsci run`
// builds it (the scene
// builder, fields.structure + fields.contact), stepped here so the tests can look at the
// contact term and the Newton iterations of every step.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "contact/MortarContact.hpp"
#include "core/config/Config.hpp"
#include "coupling/Scene.hpp"
#include "structure/StructureField.hpp"

namespace fsci::test {

struct ContactRun {
  coupling::Scene scene;
  structure::StructureField* field = nullptr;
  contact::MortarContact* contact = nullptr;
  std::vector<core::NewtonResult> newton;  // per accepted step

  explicit ContactRun(const std::string& yaml, const std::vector<std::string>& overrides = {})
      : ContactRun(core::Config::from_string(yaml, "test.yaml", overrides)) {}
  explicit ContactRun(const core::Config& cfg) {
    scene = coupling::build_scene(cfg);
    field = dynamic_cast<structure::StructureField*>(scene.fields.at(0).get());
    for (const auto& c : field->contributions().items())
      if (auto* m = dynamic_cast<contact::MortarContact*>(c.get())) contact = m;
  }

  // Runs the time frame's steps; false at the first step that does not converge.
  bool run(int max_steps = 1 << 30) {
    const double t0 = scene.time.start, dt = scene.time.dt;
    const int steps = static_cast<int>(std::lround((scene.time.end - t0) / dt));
    for (int k = 1; k <= steps && k <= max_steps; ++k) {
      if (!step(t0 + k * dt, dt)) return false;
    }
    return true;
  }
  bool step(double t, double dt) {
    field->prepare_step(t, dt);
    const core::SolveReport rep = field->solve();
    if (!rep.converged) {
      ADD_FAILURE() << "step to t = " << t << " failed: " << rep.failure;
      return false;
    }
    newton.push_back(field->last_newton());
    field->commit_step();
    return true;
  }
  const contact::ContactPair& pair(int i = 0) const { return contact->pair(i); }
};

}  // namespace fsci::test

// Fluid assembly throughput: thread CPU time of FluidField::evaluate (residual + Jacobian of the
// quad9 Taylor-Hood Navier-Stokes field, static condensation of the cell centres included) on the
// built-in DFG channel mesh of configs/dfg-2d-2.yaml (level 0, 22k DOFs), at the state of the
// first Crank-Nicolson step after prepare_step with a smooth non-zero velocity, so the
// convective terms are not trivially zero.
//
// The program uses only FluidField's public interface, so the same source builds against an
// older commit: the comparison of the generic cell loop with the former hand-written fluid loop
// (bench/results/assembly.md) builds it in two worktrees and runs the binaries alternately.
// One process prints one line: best and median thread CPU time of --repeat evaluations after
// one untimed pass (first touch of the pattern), cells/s at the best, and checksums of r and J
// (equal in both builds if the loops compute the same thing).
//
// Usage: bench_fluid_assembly [--repeat N] [--level L]
#include <time.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/config/Config.hpp"
#include "core/field/FieldContext.hpp"
#include "core/la/SparseMatrix.hpp"
#include "fluid/FluidConfig.hpp"
#include "fluid/FluidField.hpp"

namespace {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

fsci::fluid::FluidConfig load_config(int level) {
  const std::string path = std::string(FSCI_SOURCE_DIR) + "/configs/dfg-2d-2.yaml";
  fsci::core::Config cfg =
      fsci::core::Config::load(path, {"fields.fluid.mesh.level=" + std::to_string(level)});
  const fsci::core::ConfigNode root = cfg.root();
  fsci::core::FieldContext ctx;
  ctx.dimension = root.get_int("dimension");
  ctx.solver = root.optional_child("solver");
  return fsci::fluid::parse_fluid_config(root.child("fields").child("fluid"), ctx);
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 20, level = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) {
      repeat = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--level") && i + 1 < argc) {
      level = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: %s [--repeat N] [--level L]\n", argv[0]);
      return 1;
    }
  }
  fsci::fluid::FluidConfig cfg = load_config(level);
  const long cells = cfg.mesh.num_cells();
  fsci::fluid::FluidField f(std::move(cfg));
  f.prepare_step(0.01, 0.01);
  // A smooth non-zero state on every DOF (Dirichlet values included: the state is all DOFs).
  Eigen::VectorXd x = f.state();
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += 0.1 * std::sin(0.37 * static_cast<double>(i));
  f.set_state(x);

  Eigen::VectorXd r;
  fsci::core::SparseMatrix& J = f.jacobian();
  f.evaluate(r, &J);  // untimed: first touch
  std::vector<double> t(repeat);
  for (int k = 0; k < repeat; ++k) {
    const double t0 = thread_cpu_seconds();
    f.evaluate(r, &J);
    t[k] = thread_cpu_seconds() - t0;
  }
  std::vector<double> s = t;
  std::sort(s.begin(), s.end());
  double jsum = 0;
  for (int64_t k = 0; k < J.nonzeros(); ++k) jsum += std::abs(J.values()[k]);
  std::printf(
      "cells %ld dofs %d equations %d best %.6f median %.6f cells/s %.4g |r| %.17g sum|J| %.17g\n",
      cells, f.num_dofs(), f.num_equations(), s.front(), s[s.size() / 2],
      static_cast<double>(cells) / s.front(), r.norm(), jsum);
  return 0;
}

// The static load predictor: a step that changes only loads starts Newton from the linearized
// response to the load increment, solved with the factorization of the last converged step.
// It must not change the converged solution (beyond the Newton tolerance), must save
// iterations, and must add no factorization.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/generators/Shapes.hpp"
#include "structure/StructureField.hpp"

namespace fsci::structure {
namespace {

// Cook's membrane (as in bench/bench_structure.cpp): Neo-Hooke, E = 1.0985, nu = 0.3, clamped
// left edge, 1/16 shear traction on the right edge ramped with t.
StructureConfig cooks(int n, bool predictor) {
  StructureConfig c;
  c.dim = 2;
  c.newton.abs_residual = 1e-10;
  c.newton.rel_residual = 1e-12;
  c.tangent_predictor = predictor;
  BodyConfig b;
  b.mesh = core::make_cooks_membrane(n, core::CellType::quad9);
  b.material.model = MaterialModel::neo_hooke;
  b.material.elastic = {1.0985, 0.3};
  c.bodies.push_back(std::move(b));
  DirichletConfig dc;
  dc.boundary = {0, "left", true};
  dc.components = {0, 1};
  dc.values.assign(2, ScalarFunction(0.0));
  c.dirichlet.push_back(dc);
  NeumannConfig nc;
  nc.boundary = {0, "right", true};
  nc.traction = VectorFunction(std::array<ScalarFunction, 3>{
      ScalarFunction(0.0), ScalarFunction(core::Expression("0.0625*t")), ScalarFunction(0.0)});
  c.neumann.push_back(nc);
  return c;
}

struct StepsResult {
  double uy = 0;
  std::vector<int> its;
  int numeric = 0;
  std::vector<double> start_error;  // ||d_start - d_converged||, per step
};

StepsResult run_steps(bool predictor, int steps = 10) {
  StructureField f(cooks(4, predictor));
  StepsResult r;
  for (int s = 1; s <= steps; ++s) {
    f.prepare_step(double(s) / steps, 1.0 / steps);
    const Eigen::VectorXd start = f.displacement();
    const auto rep = f.solve();
    EXPECT_TRUE(rep.converged) << rep.failure;
    r.its.push_back(rep.iterations);
    r.start_error.push_back((start - f.displacement()).norm());
    f.commit_step();
  }
  MonitorConfig m;
  m.name = "uy";
  m.component = 1;
  m.point = std::array<double, 3>{48, 52, 0};
  r.uy = f.monitor_value(m);
  r.numeric = f.linear_solver().stats().numeric_count;
  return r;
}

TEST(LoadPredictor, SameSolutionFewerIterationsNoExtraFactorization) {
  const StepsResult with = run_steps(true), without = run_steps(false);
  // Both converged to ||R|| < 1e-10 N; the tip displacement (~14.6 mm) agrees far below the
  // discretization error (Q2 4x4: 0.09 mm against 14.74 mm).
  EXPECT_NEAR(with.uy, without.uy, 1e-8);
  int sum_with = 0, sum_without = 0;
  for (size_t s = 0; s < with.its.size(); ++s) {
    sum_with += with.its[s];
    sum_without += without.its[s];
    if (s == 0) {
      // No factorization to reuse before the first solve: the same Newton run.
      EXPECT_EQ(with.its[0], without.its[0]);
      EXPECT_EQ(with.start_error[0], without.start_error[0]);
    } else {
      // The predicted state's error is second order in the load increment (here below 10% of
      // the step's displacement increment, which is the plain start's error).
      EXPECT_LT(with.start_error[s], 0.1 * without.start_error[s]) << "step " << s + 1;
      EXPECT_LT(with.its[s], without.its[s]) << "step " << s + 1;
    }
  }
  std::printf("Newton iterations over 10 steps: %d with the load predictor, %d without\n", sum_with,
              sum_without);
  // One numeric factorization per Newton iteration in both: the predictor reuses the last one.
  EXPECT_EQ(with.numeric, sum_with);
  EXPECT_EQ(without.numeric, sum_without);
}

// One step only: nothing to reuse, so the predictor must leave the run unchanged.
TEST(LoadPredictor, FirstStepUnchanged) {
  const StepsResult with = run_steps(true, 1), without = run_steps(false, 1);
  EXPECT_EQ(with.its, without.its);
  EXPECT_EQ(with.uy, without.uy);
}

}  // namespace
}  // namespace fsci::structure

// NewtonSolver and the stop request (SIGINT/SIGTERM): polled after each convergence test, so a
// Ctrl-C during a long step stops within one iteration, unconverged (the caller rolls back),
// while an iterate that has converged is still returned as converged.
#include <gtest/gtest.h>

#include <csignal>

#include "core/la/LinearSolver.hpp"
#include "core/nonlinear/NewtonSolver.hpp"
#include "core/util/StopSignal.hpp"

namespace fsci::core {
namespace {

// R = x - 1 with J = 1.25: each iteration removes 80 % of the error (linear convergence, about
// a dozen iterations to 1e-8); a real SIGINT is raised during evaluation number `raise_at`.
class SlowSystem final : public NewtonSystem {
 public:
  explicit SlowSystem(int raise_at) : raise_at_(raise_at) {
    SparsityBuilder b(1);
    b.add_entry(0, 0);
    b.build(J);
  }
  void evaluate(Eigen::VectorXd& r, SparseMatrix* Jp) override {
    ++evaluations;
    if (evaluations == raise_at_) std::raise(SIGINT);
    r.resize(1);
    r[0] = x_ - 1.0;
    if (Jp) {
      Jp->set_zero();
      Jp->add_entry(0, 0, 1.25);
    }
  }
  void apply_increment(const Eigen::VectorXd& dx, double scale) override { x_ += scale * dx[0]; }
  SparseMatrix J;
  int evaluations = 0;
  double x_ = 2.0;

 private:
  int raise_at_;
};

NewtonResult solve(SlowSystem& sys, NewtonParams p = {}) {
  LinearSolverParams lp;
  lp.kind = LinearSolverKind::sparse_lu;
  NewtonSolver s(p, make_linear_solver(lp));
  return s.solve(sys, sys.J);
}

class NewtonStop : public ::testing::Test {
 protected:
  void SetUp() override {
    install_stop_handlers();
    clear_stop_signal();
  }
  void TearDown() override { clear_stop_signal(); }
};

TEST_F(NewtonStop, SignalDuringAnIterationStopsBeforeTheNextLinearSolve) {
  SlowSystem sys(3);  // the signal arrives during iteration 2's evaluation
  const NewtonResult res = solve(sys);
  EXPECT_FALSE(res.converged);
  EXPECT_EQ(stop_signal(), SIGINT);
  EXPECT_EQ(res.iterations, 2);
  EXPECT_EQ(sys.evaluations, 3) << "Newton went on iterating after the stop request";
  EXPECT_EQ(res.increment_norms.size(), 2u) << "a linear solve after the stop request";
  EXPECT_NE(res.failure.find("stopped by SIGINT at iteration 2"), std::string::npos) << res.failure;
}

TEST_F(NewtonStop, WithoutASignalTheSameSystemNeedsManyIterations) {
  SlowSystem sys(0);
  const NewtonResult res = solve(sys);
  ASSERT_TRUE(res.converged) << res.failure;
  EXPECT_GT(res.iterations, 8);  // so the stop above cut the solve short
  EXPECT_EQ(stop_signal(), 0);
}

TEST_F(NewtonStop, AnIterateThatConvergedIsKept) {
  NewtonParams p;
  p.rel_residual = 1e-2;  // converges at iteration 3 (0.2^3 = 8e-3)
  SlowSystem probe(0);
  const int converged_at = solve(probe, p).iterations;
  ASSERT_EQ(converged_at, 3);
  SlowSystem sys(converged_at + 1);  // the signal arrives in the evaluation that converges
  const NewtonResult res = solve(sys, p);
  EXPECT_TRUE(res.converged) << res.failure;
  EXPECT_EQ(stop_signal(), SIGINT) << "the request stays for the time loop to see";
}

}  // namespace
}  // namespace fsci::core

// NewtonParams::method (full, modified, inexact) and line_search (backtracking, armijo) on a
// nonlinear reaction-diffusion system, -Lap u + u^3 = f, on a 2D and a 3D grid (SPD tangent,
// CHOLMOD): every combination ends at full Newton's answer to the Newton tolerance, modified and
// inexact Newton factorize less often, a line search costs no evaluation while full steps are
// good, and Armijo's backtracking brings home a start where full steps diverge (atan).
#include <gtest/gtest.h>

#include <cmath>

#include "core/la/LinearSolver.hpp"
#include "core/nonlinear/NewtonSolver.hpp"

namespace fsci::core {
namespace {

// R(u) = A u + u.^3 - f from u = 4, with A the 5- or 7-point Laplacian on an m^dim grid (Dirichlet
// boundary eliminated), J = A + 3 diag(u.^2).
class ReactionDiffusion final : public NewtonSystem {
 public:
  ReactionDiffusion(int dim, int m, double f) : dim_(dim), m_(m), f_(f) {
    n_ = dim == 2 ? m * m : m * m * m;
    // From above the solution (u* < 3.1) Newton's iterates fall monotonically, and so does |r|:
    // every full step is good.
    u_.setConstant(n_, 4.0);
    SparsityBuilder b(n_);
    for (int p = 0; p < n_; ++p) {
      b.add_entry(p, p);
      for (int q : neighbours(p)) b.add_entry(p, q);
    }
    b.build(J);
    J.set_symmetric(true);
  }
  void evaluate(Eigen::VectorXd& r, SparseMatrix* Jp) override {
    r.resize(n_);
    if (Jp) Jp->set_zero();
    for (int p = 0; p < n_; ++p) {
      const auto nb = neighbours(p);
      double s = 2.0 * dim_ * u_[p];
      for (int q : nb) s -= u_[q];
      r[p] = s + u_[p] * u_[p] * u_[p] - f_;
      if (!Jp) continue;
      Jp->add_entry(p, p, 2.0 * dim_ + 3.0 * u_[p] * u_[p]);
      for (int q : nb) Jp->add_entry(p, q, -1.0);
    }
  }
  void apply_increment(const Eigen::VectorXd& dx, double scale) override { u_ += scale * dx; }
  double state_norm(int) const override { return u_.norm(); }
  void set_load(double f) { f_ = f; }

  SparseMatrix J;
  Eigen::VectorXd u_;

 private:
  std::vector<int> neighbours(int p) const {
    std::vector<int> out;
    const int stride[3] = {1, m_, m_ * m_};
    int rest = p;
    for (int d = 0; d < dim_; ++d) {
      const int i = rest % m_;
      rest /= m_;
      if (i > 0) out.push_back(p - stride[d]);
      if (i + 1 < m_) out.push_back(p + stride[d]);
    }
    return out;
  }
  int dim_, m_, n_;
  double f_;
};

NewtonParams params(NewtonMethod method, LineSearch ls) {
  NewtonParams p;
  p.max_iterations = 60;
  p.test = ConvergenceTest::residual;
  p.rel_residual = 1e-10;
  p.method = method;
  p.line_search = ls;
  return p;
}

NewtonSolver solver(const NewtonParams& p) {
  LinearSolverParams lp;
  lp.kind = LinearSolverKind::cholmod;
  return NewtonSolver(p, make_linear_solver(lp));
}

struct Case {
  int dim, m;
};

class NewtonMethods : public ::testing::TestWithParam<Case> {};

TEST_P(NewtonMethods, EveryMethodEndsAtFullNewtonsAnswer) {
  const auto [dim, m] = GetParam();
  const double f = 30.0;  // u up to ~2.9: u^3 dominates the Laplacian's diagonal
  ReactionDiffusion ref(dim, m, f);
  auto full = solver(params(NewtonMethod::full, LineSearch::none));
  const NewtonResult rf = full.solve(ref, ref.J);
  ASSERT_TRUE(rf.converged) << rf.failure;
  EXPECT_EQ(rf.factorizations, rf.iterations);
  EXPECT_GT(rf.iterations, 4);  // nonlinear enough to tell the methods apart
  const double scale = ref.u_.norm();
  const double lambda_min = 3.0 * ref.u_.array().square().minCoeff();
  ASSERT_GT(lambda_min, 1.0);

  for (NewtonMethod method : {NewtonMethod::full, NewtonMethod::modified, NewtonMethod::inexact})
    for (LineSearch ls : {LineSearch::none, LineSearch::backtracking, LineSearch::armijo}) {
      ReactionDiffusion sys(dim, m, f);
      auto s = solver(params(method, ls));
      const NewtonResult r = s.solve(sys, sys.J);
      const std::string what = "method " + std::to_string(static_cast<int>(method)) +
                               ", line search " + std::to_string(static_cast<int>(ls));
      ASSERT_TRUE(r.converged) << what << ": " << r.failure;
      EXPECT_LE(r.residual_norms.back(), 1e-10 * r.residual_norms.front()) << what;
      // |u - u_full| <= |J^-1| (|r| + |r_full|) to first order, and |J^-1| <= 1 / (3 min u^2)
      // since J = A + 3 diag(u^2) with A positive definite (factor 1.5 for the linearization).
      const double bound = 1.5 * (r.residual_norms.back() + rf.residual_norms.back()) / lambda_min;
      EXPECT_LE((sys.u_ - ref.u_).norm(), bound) << what;
      EXPECT_LT(bound, 1e-9 * scale) << what;
      if (method == NewtonMethod::modified) {
        EXPECT_LT(r.factorizations, r.iterations) << what;
        EXPECT_LT(r.tangents, r.evaluations) << what;  // residual-only iterations
      }
      if (method == NewtonMethod::inexact) {
        EXPECT_LT(r.factorizations, rf.factorizations) << what;
        EXPECT_GT(r.krylov_iterations, 0) << what;
      }
      // Full steps are good here: a line search adds no evaluation.
      if (ls != LineSearch::none && method == NewtonMethod::full) {
        EXPECT_EQ(r.evaluations, rf.evaluations) << what;
      }
    }
}

INSTANTIATE_TEST_SUITE_P(Grids, NewtonMethods, ::testing::Values(Case{2, 30}, Case{3, 10}),
                         [](const auto& info) { return std::to_string(info.param.dim) + "d"; });

// Modified Newton keeps its factorization from one solve to the next (same pattern): a second
// load step close to the first starts without assembling or factorizing a tangent.
TEST(NewtonMethods, ModifiedKeepsTheFactorizationAcrossSolves) {
  ReactionDiffusion sys(2, 20, 20.0);
  auto s = solver(params(NewtonMethod::modified, LineSearch::none));
  const NewtonResult first = s.solve(sys, sys.J);
  ASSERT_TRUE(first.converged) << first.failure;
  EXPECT_GE(first.factorizations, 1);
  sys.set_load(20.5);
  const NewtonResult second = s.solve(sys, sys.J);
  ASSERT_TRUE(second.converged) << second.failure;
  EXPECT_EQ(second.tangents, second.factorizations);
  EXPECT_LT(second.factorizations, second.iterations);
  // A new pattern drops the kept factorization: the first iteration factorizes.
  ReactionDiffusion other(2, 21, 20.0);
  const NewtonResult third = s.solve(other, other.J);
  ASSERT_TRUE(third.converged) << third.failure;
  EXPECT_GE(third.factorizations, 1);
  EXPECT_GE(third.tangents, 1);
}

// R_i = atan(x_i) from x = 3: full Newton steps overshoot and grow (|x| -> 9.5, -124, ...);
// a line search that keeps only steps that reduce |r| converges to 0.
class Atan final : public NewtonSystem {
 public:
  explicit Atan(int n) : x_(Eigen::VectorXd::Constant(n, 3.0)) {
    SparsityBuilder b(n);
    for (int i = 0; i < n; ++i) b.add_entry(i, i);
    b.build(J);
    J.set_symmetric(true);
  }
  void evaluate(Eigen::VectorXd& r, SparseMatrix* Jp) override {
    r = x_.array().atan().matrix();
    if (!Jp) return;
    Jp->set_zero();
    for (int i = 0; i < x_.size(); ++i) Jp->add_entry(i, i, 1.0 / (1.0 + x_[i] * x_[i]));
  }
  void apply_increment(const Eigen::VectorXd& dx, double scale) override { x_ += scale * dx; }
  SparseMatrix J;
  Eigen::VectorXd x_;
};

TEST(NewtonLineSearch, ArmijoAndBacktrackingConvergeWhereFullStepsDiverge) {
  NewtonParams p = params(NewtonMethod::full, LineSearch::none);
  p.abs_residual = 1e-12;
  p.rel_residual = 0;
  p.max_iterations = 30;
  {
    Atan sys(3);
    auto s = solver(p);
    EXPECT_FALSE(s.solve(sys, sys.J).converged);
  }
  for (LineSearch ls : {LineSearch::backtracking, LineSearch::armijo}) {
    p.line_search = ls;
    Atan sys(3);
    auto s = solver(p);
    const NewtonResult r = s.solve(sys, sys.J);
    ASSERT_TRUE(r.converged) << r.failure;
    EXPECT_LT(sys.x_.lpNorm<Eigen::Infinity>(), 1e-12);
    EXPECT_LT(r.iterations, 12);
  }
}

}  // namespace
}  // namespace fsci::core

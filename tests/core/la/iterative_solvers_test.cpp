// Krylov solvers (BiCGSTAB + ILUT, GMRES + ILUT, CG + incomplete Cholesky or Jacobi): the true
// residual reaches the tolerance, CG stays within its Chebyshev iteration bound, iteration
// limits throw with the stats filled, and the preconditioner ordering is kept per pattern.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/la/EigenSolvers.hpp"
#include "core/la/LinearSolver.hpp"
#include "solver_test_matrices.hpp"

namespace fsci::core {
namespace {

using test::Storage;

enum class Krylov { bicgstab, gmres, cg_ic, cg_jacobi };

std::unique_ptr<LinearSolver> make(Krylov k, const LinearSolverParams& p) {
  switch (k) {
    case Krylov::bicgstab:
      return std::make_unique<BicgstabSolver>(p);
    case Krylov::gmres:
      return std::make_unique<GmresSolver>(p);
    case Krylov::cg_ic:
      return std::make_unique<CgSolver>(p, CgPreconditioner::incomplete_cholesky);
    case Krylov::cg_jacobi:
      return std::make_unique<CgSolver>(p, CgPreconditioner::diagonal);
  }
  return nullptr;
}

std::string krylov_name(const ::testing::TestParamInfo<Krylov>& info) {
  const char* names[] = {"bicgstab", "gmres", "cg_ic", "cg_jacobi"};
  return names[static_cast<int>(info.param)];
}

class KrylovSolver : public ::testing::TestWithParam<Krylov> {};
class NonsymmetricKrylovSolver : public ::testing::TestWithParam<Krylov> {};

TEST_P(KrylovSolver, ReachesToleranceOnLaplacian) {
  for (double tol : {1e-6, 1e-10}) {
    SparseMatrix A;
    test::laplacian(A, 30);
    LinearSolverParams p;
    p.tolerance = tol;
    auto s = make(GetParam(), p);
    const Eigen::VectorXd b = test::random_vector(A.rows());
    s->factorize(A);
    Eigen::VectorXd x;
    s->solve(b, x);
    const double res = test::relative_residual(A, x, b);
    EXPECT_LE(res, tol);
    EXPECT_NEAR(s->stats().last_residual, res, 1e-3 * tol);
    EXPECT_GT(s->stats().last_iterations, 0);
  }
}

TEST_P(NonsymmetricKrylovSolver, ReachesToleranceOnAdvectionDiffusion) {
  SparseMatrix A;
  test::advection_diffusion(A, 30);
  LinearSolverParams p;
  auto s = make(GetParam(), p);
  const Eigen::VectorXd b = test::random_vector(A.rows());
  s->factorize(A);
  Eigen::VectorXd x;
  s->solve(b, x);
  EXPECT_LE(test::relative_residual(A, x, b), p.tolerance);
  EXPECT_LE(s->stats().last_residual, p.tolerance);
}

TEST_P(KrylovSolver, ReusesPatternAnalysisWhilePatternHolds) {
  const int m = 16;
  SparseMatrix A;
  test::laplacian(A, m);
  auto s = make(GetParam(), LinearSolverParams{});
  const Eigen::VectorXd b = test::random_vector(A.rows());
  Eigen::VectorXd x;
  for (int k = 0; k < 3; ++k) {
    test::fill_grid(A, m, 0.2 * k, 0.0, 0.0);
    s->factorize(A);
    s->solve(b, x);
    EXPECT_LE(test::relative_residual(A, x, b), 1e-10);
  }
  EXPECT_EQ(s->stats().symbolic_count, 1);
  EXPECT_EQ(s->stats().numeric_count, 3);
  // The same pattern rebuilt keeps its id: no new analysis; another size needs one.
  test::laplacian(A, m);
  s->factorize(A);
  s->solve(b, x);
  EXPECT_LE(test::relative_residual(A, x, b), 1e-10);
  EXPECT_EQ(s->stats().symbolic_count, 1);
  test::laplacian(A, m + 1);
  const Eigen::VectorXd b2 = test::random_vector(A.rows());
  s->factorize(A);
  s->solve(b2, x);
  EXPECT_LE(test::relative_residual(A, x, b2), 1e-10);
  EXPECT_EQ(s->stats().symbolic_count, 2);
}

TEST_P(KrylovSolver, IterationLimitThrowsWithStatsFilled) {
  SparseMatrix A;
  test::laplacian(A, 30);
  LinearSolverParams p;
  p.tolerance = 1e-12;
  p.max_iterations = 3;
  auto s = make(GetParam(), p);
  s->factorize(A);
  const Eigen::VectorXd b = test::random_vector(A.rows());
  Eigen::VectorXd x;
  try {
    s->solve(b, x);
    ADD_FAILURE() << "no exception";
  } catch (const LinearSolverError& e) {
    EXPECT_NE(std::string(e.what()).find("not converged after 3 iterations"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(s->stats().last_iterations, 3);
  EXPECT_GT(s->stats().last_residual, p.tolerance);
  EXPECT_NEAR(s->stats().last_residual, test::relative_residual(A, x, b), 1e-12);
}

TEST_P(KrylovSolver, ZeroRhsGivesZeroWithoutIterations) {
  SparseMatrix A;
  test::laplacian(A, 6);
  auto s = make(GetParam(), LinearSolverParams{});
  s->factorize(A);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(A.rows()), x = Eigen::VectorXd::Ones(A.rows());
  s->solve(b, x);
  EXPECT_EQ(x.norm(), 0.0);
  EXPECT_EQ(s->stats().last_iterations, 0);
}

TEST_P(KrylovSolver, SolvesInPlaceWhenRhsAndSolutionAlias) {
  SparseMatrix A;
  test::laplacian(A, 10);
  const Eigen::VectorXd b = test::random_vector(A.rows());
  auto s = make(GetParam(), LinearSolverParams{});
  s->factorize(A);
  Eigen::VectorXd y = b;
  s->solve(y, y);
  EXPECT_LE(test::relative_residual(A, y, b), 1e-10);
}

TEST_P(KrylovSolver, SolveBeforeFactorizeThrows) {
  auto s = make(GetParam(), LinearSolverParams{});
  Eigen::VectorXd b = Eigen::VectorXd::Ones(4), x;
  EXPECT_THROW(s->solve(b, x), LinearSolverError);
}

INSTANTIATE_TEST_SUITE_P(All, KrylovSolver,
                         ::testing::Values(Krylov::bicgstab, Krylov::gmres, Krylov::cg_ic,
                                           Krylov::cg_jacobi),
                         krylov_name);
INSTANTIATE_TEST_SUITE_P(All, NonsymmetricKrylovSolver,
                         ::testing::Values(Krylov::bicgstab, Krylov::gmres), krylov_name);

// With a constant diagonal, Jacobi-CG is plain CG, so ||r_k|| / ||r_0|| <= 2 sqrt(kappa) q^k,
// q = (sqrt(kappa) - 1) / (sqrt(kappa) + 1), with kappa = cot^2(pi / (2 (m + 1))) the
// condition number of the m x m 5-point Laplacian. Incomplete Cholesky must need fewer.
TEST(Cg, IterationsWithinChebyshevBoundAndIncompleteCholeskyFaster) {
  const int m = 30;
  SparseMatrix A;
  test::laplacian(A, m);
  LinearSolverParams p;
  p.tolerance = 1e-10;
  const Eigen::VectorXd b = test::random_vector(A.rows());
  Eigen::VectorXd x;

  const double t = std::tan(std::numbers::pi / (2.0 * (m + 1)));
  const double sk = 1.0 / t;  // sqrt(kappa)
  const double q = (sk - 1.0) / (sk + 1.0);
  const int bound = static_cast<int>(std::ceil(std::log(p.tolerance / (2.0 * sk)) / std::log(q)));

  CgSolver jacobi(p, CgPreconditioner::diagonal);
  jacobi.factorize(A);
  jacobi.solve(b, x);
  const int it_jacobi = jacobi.stats().last_iterations;
  EXPECT_LE(it_jacobi, bound);  // measured 107, bound 263

  CgSolver ic(p, CgPreconditioner::incomplete_cholesky);
  ic.factorize(A);
  ic.solve(b, x);
  EXPECT_LE(test::relative_residual(A, x, b), p.tolerance);
  // IC(0) in AMD order: 57 iterations measured (AMD order weakens IC(0) against the natural one).
  EXPECT_LT(ic.stats().last_iterations, it_jacobi)
      << "IC " << ic.stats().last_iterations << " vs Jacobi " << it_jacobi;
}

TEST(Cg, OneTriangleStorageThrows) {
  SparseMatrix A;
  test::laplacian(A, 6, 0.0, Storage::lower);
  CgSolver s(LinearSolverParams{}, CgPreconditioner::diagonal);
  EXPECT_THROW(s.factorize(A), LinearSolverError);
}

// Restarts: with a restart length far below the iteration count GMRES still converges.
TEST(Gmres, ShortRestartConverges) {
  SparseMatrix A;
  test::advection_diffusion(A, 30);
  LinearSolverParams p;
  p.gmres_restart = 5;
  p.ilut_fill_factor = 1;
  p.ilut_drop_tolerance = 1e-2;
  GmresSolver s(p);
  s.factorize(A);
  const Eigen::VectorXd b = test::random_vector(A.rows());
  Eigen::VectorXd x;
  s.solve(b, x);
  EXPECT_LE(test::relative_residual(A, x, b), p.tolerance);
  EXPECT_GT(s.stats().last_iterations, p.gmres_restart);
}

}  // namespace
}  // namespace fsci::core

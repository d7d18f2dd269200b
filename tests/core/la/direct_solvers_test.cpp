// Direct solvers (UMFPACK, CHOLMOD, KLU, Eigen SparseLU): residuals at round-off on an SPD
// Laplacian and a nonsymmetric advection-diffusion matrix, reuse of the symbolic analysis while
// the pattern holds, singular and indefinite matrices reported as LinearSolverError.
#include <gtest/gtest.h>

#include <string>

#include "core/la/CholmodSolver.hpp"
#include "core/la/LinearSolver.hpp"
#include "solver_test_matrices.hpp"

namespace fsci::core {
namespace {

using test::Storage;

std::unique_ptr<LinearSolver> make(LinearSolverKind kind) {
  LinearSolverParams p;
  p.kind = kind;
  return make_linear_solver(p);
}

class DirectSolver : public ::testing::TestWithParam<LinearSolverKind> {};
class GeneralDirectSolver : public ::testing::TestWithParam<LinearSolverKind> {};

std::string kind_name(const ::testing::TestParamInfo<LinearSolverKind>& info) {
  std::string s = linear_solver_name(info.param);
  for (char& c : s)
    if (c == '-') c = '_';
  return s;
}

TEST_P(DirectSolver, SolvesLaplacianToRoundOff) {
  SparseMatrix A;
  test::laplacian(A, 20);
  const Eigen::VectorXd b = test::random_vector(A.rows());
  auto s = make(GetParam());
  s->factorize(A);
  Eigen::VectorXd x;
  s->solve(b, x);
  EXPECT_LT(test::relative_residual(A, x, b), 1e-10);
  EXPECT_EQ(s->stats().symbolic_count, 1);
  EXPECT_EQ(s->stats().numeric_count, 1);
}

TEST_P(GeneralDirectSolver, SolvesAdvectionDiffusionToRoundOff) {
  SparseMatrix A;
  test::advection_diffusion(A, 20);
  ASSERT_GT((A.eigen() - SparseMatrixType(A.eigen().transpose())).norm(), 1.0);  // nonsymmetric
  const Eigen::VectorXd b = test::random_vector(A.rows());
  auto s = make(GetParam());
  s->factorize(A);
  Eigen::VectorXd x;
  s->solve(b, x);
  EXPECT_LT(test::relative_residual(A, x, b), 1e-10);
}

// Values change, the pattern does not: one analysis. A pattern rebuilt with the same structure
// keeps its id (no new analysis); a different size needs a new one.
TEST_P(DirectSolver, ReusesSymbolicAnalysisWhilePatternHolds) {
  const int m = 12;
  SparseMatrix A;
  test::laplacian(A, m);
  auto s = make(GetParam());
  const Eigen::VectorXd b = test::random_vector(A.rows());
  Eigen::VectorXd x;
  for (int k = 0; k < 4; ++k) {
    test::fill_grid(A, m, 0.5 * k, 0.0, 0.0);
    s->factorize(A);
    s->solve(b, x);
    EXPECT_LT(test::relative_residual(A, x, b), 1e-10) << "k = " << k;
    EXPECT_EQ(s->stats().symbolic_count, 1);
    EXPECT_EQ(s->stats().numeric_count, k + 1);
  }
  const auto old_id = A.pattern_id();
  test::laplacian(A, m, 1.0);
  ASSERT_EQ(A.pattern_id(), old_id);
  s->factorize(A);
  s->solve(b, x);
  EXPECT_LT(test::relative_residual(A, x, b), 1e-10);
  EXPECT_EQ(s->stats().symbolic_count, 1);

  SparseMatrix B;
  test::laplacian(B, m + 3);
  const Eigen::VectorXd bb = test::random_vector(B.rows(), 3);
  s->factorize(B);
  s->solve(bb, x);
  EXPECT_EQ(x.size(), B.rows());
  EXPECT_LT(test::relative_residual(B, x, bb), 1e-10);
  EXPECT_EQ(s->stats().symbolic_count, 2);
  EXPECT_EQ(s->stats().numeric_count, 6);
}

// Row and column 17 zeroed (values only, the pattern keeps them): exactly singular.
void make_singular(SparseMatrix& A, int m) {
  test::laplacian(A, m);
  const int k = 17;
  auto& M = A.eigen();
  for (int j = 0; j < M.cols(); ++j)
    for (SparseMatrixType::InnerIterator it(M, j); it; ++it)
      if (it.row() == k || it.col() == k) it.valueRef() = 0.0;
}

TEST_P(DirectSolver, SingularMatrixThrowsAndSolverRecovers) {
  const int m = 8;
  SparseMatrix A;
  make_singular(A, m);
  auto s = make(GetParam());
  try {
    s->factorize(A);
    ADD_FAILURE() << "no exception";
  } catch (const LinearSolverError& e) {
    // The message names the solver and the reason.
    const std::string what = e.what();
    const std::string who = GetParam() == LinearSolverKind::umfpack   ? "UMFPACK"
                            : GetParam() == LinearSolverKind::cholmod ? "CHOLMOD"
                            : GetParam() == LinearSolverKind::klu     ? "KLU"
                                                                      : "SparseLU";
    const std::string why =
        GetParam() == LinearSolverKind::cholmod ? "not positive definite" : "singular";
    EXPECT_NE(what.find(who), std::string::npos) << what;
    EXPECT_NE(what.find(why), std::string::npos) << what;
  }
  Eigen::VectorXd x;
  const Eigen::VectorXd b = test::random_vector(A.rows());
  EXPECT_THROW(s->solve(b, x), LinearSolverError);  // nothing valid to solve with

  // Same pattern, regular values: the analysis is reused.
  test::fill_grid(A, m, 0.0, 0.0, 0.0);
  s->factorize(A);
  s->solve(b, x);
  EXPECT_LT(test::relative_residual(A, x, b), 1e-10);
  EXPECT_EQ(s->stats().symbolic_count, 1);
}

TEST_P(DirectSolver, SolveBeforeFactorizeThrows) {
  auto s = make(GetParam());
  Eigen::VectorXd b = Eigen::VectorXd::Ones(4), x;
  EXPECT_THROW(s->solve(b, x), LinearSolverError);
}

TEST_P(DirectSolver, SolvesInPlaceWhenRhsAndSolutionAlias) {
  SparseMatrix A;
  test::laplacian(A, 10);
  const Eigen::VectorXd b = test::random_vector(A.rows());
  auto s = make(GetParam());
  s->factorize(A);
  Eigen::VectorXd x;
  s->solve(b, x);
  Eigen::VectorXd y = b;
  s->solve(y, y);
  EXPECT_LT((y - x).norm(), 1e-13 * x.norm());
}

TEST_P(DirectSolver, WrongRhsSizeThrows) {
  SparseMatrix A;
  test::laplacian(A, 5);
  auto s = make(GetParam());
  s->factorize(A);
  Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows() + 1), x;
  EXPECT_THROW(s->solve(b, x), LinearSolverError);
}

INSTANTIATE_TEST_SUITE_P(All, DirectSolver,
                         ::testing::Values(LinearSolverKind::umfpack, LinearSolverKind::cholmod,
                                           LinearSolverKind::klu, LinearSolverKind::sparse_lu),
                         kind_name);
INSTANTIATE_TEST_SUITE_P(All, GeneralDirectSolver,
                         ::testing::Values(LinearSolverKind::umfpack, LinearSolverKind::klu,
                                           LinearSolverKind::sparse_lu),
                         kind_name);

// K - I: the smallest Laplacian eigenvalue 8 sin^2(pi / 22) = 0.16 < 1 < the largest, and no
// eigenvalue 4 - 2 cos(i pi / 11) - 2 cos(j pi / 11) equals 1: indefinite and regular.
TEST(Cholmod, IndefiniteMatrixThrowsAndSolverRecovers) {
  const int m = 10;
  SparseMatrix A;
  test::laplacian(A, m, -1.0);
  CholmodSolver s;
  try {
    s.factorize(A);
    FAIL() << "no exception";
  } catch (const LinearSolverError& e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
  }
  // The same matrix is regular: the LU solvers handle it.
  auto lu = make(LinearSolverKind::umfpack);
  lu->factorize(A);
  const Eigen::VectorXd b = test::random_vector(A.rows());
  Eigen::VectorXd x;
  lu->solve(b, x);
  EXPECT_LT(test::relative_residual(A, x, b), 1e-10);

  test::fill_grid(A, m, 0.0, 0.0, 0.0);
  s.factorize(A);
  s.solve(b, x);
  EXPECT_LT(test::relative_residual(A, x, b), 1e-10);
  EXPECT_EQ(s.stats().symbolic_count, 1);
  EXPECT_EQ(s.stats().numeric_count, 1);
}

// One stored triangle is enough; CHOLMOD reads the one that is there.
TEST(Cholmod, ReadsWhicheverTriangleIsStored) {
  const int m = 15;
  SparseMatrix full;
  test::laplacian(full, m, 0.3);
  const Eigen::VectorXd b = test::random_vector(full.rows());
  Eigen::VectorXd x_full;
  CholmodSolver s_full;
  s_full.factorize(full);
  s_full.solve(b, x_full);
  EXPECT_EQ(s_full.stype(), 1);  // the upper triangle: one transpose fewer per factorization

  for (Storage st : {Storage::lower, Storage::upper}) {
    SparseMatrix A;
    test::laplacian(A, m, 0.3, st);
    ASSERT_LT(A.nonzeros(), full.nonzeros());
    CholmodSolver s;
    s.factorize(A);
    Eigen::VectorXd x;
    s.solve(b, x);
    EXPECT_EQ(s.stype(), st == Storage::lower ? -1 : 1);
    EXPECT_LT(test::relative_residual(A, x, b, st), 1e-10);
    EXPECT_LT((x - x_full).norm(), 1e-12 * x_full.norm());
  }
}

// UMFPACK keeps a copy of the factorized values for its iterative refinement, so changing A
// after factorize() does not change what solve() solves.
TEST(Umfpack, SolveUsesTheFactorizedValues) {
  const int m = 10;
  SparseMatrix A;
  test::advection_diffusion(A, m);
  const SparseMatrixType A0 = A.eigen();
  auto s = make(LinearSolverKind::umfpack);
  s->factorize(A);
  test::fill_grid(A, m, 2.0, 0.1, 0.1);
  const Eigen::VectorXd b = test::random_vector(A.rows());
  Eigen::VectorXd x;
  s->solve(b, x);
  EXPECT_LT((b - A0 * x).norm() / b.norm(), 1e-12);
}

}  // namespace
}  // namespace fsci::core

// SparseMatrix: rectangular patterns, scatter with offsets, the checked scatter (a missing
// pattern entry aborts naming the row, the column, the matrix and the caller), and pattern ids
// that survive a rebuild with the same entries (no new symbolic analysis).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "core/la/LinearSolver.hpp"
#include "core/la/MatrixBlock.hpp"
#include "core/la/SparseMatrix.hpp"
#include "solver_test_matrices.hpp"

namespace fsci::core {
namespace {

// 1D Laplacian pattern (tridiagonal) on n unknowns.
void tridiagonal(SparseMatrix& A, int n) {
  SparsityBuilder b(n);
  for (int i = 0; i + 1 < n; ++i) {
    const int e[2] = {i, i + 1};
    b.add(e);
  }
  b.build(A);
}

TEST(SparseMatrix, RectangularPatternAndOffsets) {
  // 3 x 5: entries (0,1) (2,1) (1,4) (0,0); then a 2x2 block at offset (1, 3).
  SparsityBuilder b(3, 5);
  b.add_entry(0, 1);
  b.add_entry(2, 1);
  b.add_entry(1, 4);
  b.add_entry(0, 0);
  const int r[2] = {0, 1}, c[2] = {0, 1};
  b.add(r, c, 1, 3);  // rows 1,2 x cols 3,4
  SparseMatrix A;
  EXPECT_TRUE(b.build(A));
  EXPECT_EQ(A.rows(), 3);
  EXPECT_EQ(A.cols(), 5);
  EXPECT_FALSE(A.square());
  EXPECT_EQ(A.nonzeros(), 3 + 4);  // (1,4) is inside the block
  const double K[4] = {1, 2, 3, 4};
  A.add(r, c, K, 1, 3);
  A.add_entry(0, 1, 5.0);
  const Eigen::MatrixXd D(A.eigen());
  EXPECT_EQ(D(1, 3), 1.0);
  EXPECT_EQ(D(1, 4), 2.0);
  EXPECT_EQ(D(2, 3), 3.0);
  EXPECT_EQ(D(2, 4), 4.0);
  EXPECT_EQ(D(0, 1), 5.0);
  EXPECT_EQ(A.find(2, 0), -1);
}

TEST(SparseMatrix, SquareElementBlockAtAnOffset) {
  // A 6 x 6 matrix whose lower-right 4 x 4 block is a tridiagonal field matrix.
  SparseMatrix field;
  tridiagonal(field, 4);
  SparsityBuilder b(6);
  b.add_pattern(field, 2, 2);
  b.add_entry(0, 0);
  b.add_entry(1, 1);
  SparseMatrix A;
  b.build(A);
  const MatrixBlock view(A, 2, 2, 4, 4);
  const int eq[2] = {2, 1};  // unsorted on purpose
  const double Ke[4] = {1, -1, -1, 1};
  view.add_square<2>(eq, Ke);
  const std::vector<int> idx = {3, -1, 2};  // a constrained DOF in the middle
  const double K3[9] = {10, 0, 20, 0, 0, 0, 30, 0, 40};
  view.add_square(idx, K3);
  const Eigen::MatrixXd D(A.eigen());
  EXPECT_EQ(D(4, 4), 1.0 + 40.0);  // local (2, 2)
  EXPECT_EQ(D(3, 3), 1.0);
  EXPECT_EQ(D(4, 3), -1.0);
  EXPECT_EQ(D(5, 5), 10.0);
  EXPECT_EQ(D(5, 4), 20.0);
  EXPECT_EQ(D(4, 5), 30.0);
}

// The check: a pattern without (3, 0), an element that couples 0 and 3.
void provoke_missing_entry(bool checked_entry_point) {
  SparseMatrix A;
  tridiagonal(A, 4);
  A.set_label("test matrix");
  const int eq[2] = {0, 3};
  const double Ke[4] = {1, 2, 3, 4};
  if (checked_entry_point)
    A.add_square_checked<2>(eq, Ke);
  else
    A.add_square<2>(eq, Ke);
}

// Runs in every build type: the always-checked entry point (how the Release CI build exercises
// the check).
TEST(CheckedScatterDeathTest, CheckedEntryPointAbortsNamingTheEntry) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(provoke_missing_entry(true),
               "not in the pattern: entry \\(row 3, column 0\\) of test matrix \\(4 x 4\\); "
               "called from .*sparse_matrix_test.cpp");
  SparseMatrix A;
  tridiagonal(A, 4);
  EXPECT_DEATH(A.add_entry_checked(0, 2, 1.0), "entry \\(row 0, column 2\\) of an unnamed matrix");
  EXPECT_DEATH(A.add_entry_checked(0, 7, 1.0), "index out of range: entry \\(row 0, column 7\\)");
}

// Debug and sanitizer builds check the ordinary scatter too (the debug preset runs this).
TEST(CheckedScatterDeathTest, DebugBuildChecksEveryScatter) {
  if (!kCheckedScatter) GTEST_SKIP() << "Release build: add() trusts the pattern (zero cost)";
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(provoke_missing_entry(false), "entry \\(row 3, column 0\\) of test matrix");
  SparseMatrix A;
  tridiagonal(A, 4);
  const std::vector<int> idx = {0, 2};
  const double K[4] = {1, 1, 1, 1};
  EXPECT_DEATH(A.add(idx, K), "entry \\(row 2, column 0\\)");
  EXPECT_DEATH(A.add_entry(3, 1, 1.0), "entry \\(row 3, column 1\\)");
  SparseMatrix B;
  tridiagonal(B, 6);
  const MatrixBlock view(B, 2, 2, 4, 4);
  EXPECT_DEATH(view.add_entry(0, 3, 1.0), "entry \\(row 2, column 5\\)");
}

// Release: add_entry outside the pattern drops the value (it never writes elsewhere).
TEST(SparseMatrix, UncheckedAddEntryOutsideThePatternWritesNothing) {
  if (kCheckedScatter) GTEST_SKIP() << "checked build: this aborts (see the death tests)";
  SparseMatrix A;
  tridiagonal(A, 4);
  A.add_entry(0, 3, 1.0);
  EXPECT_EQ(Eigen::MatrixXd(A.eigen()).cwiseAbs().sum(), 0.0);
}

// A pattern rebuilt with the same entries keeps its id, so the solver does not redo its
// symbolic analysis; a changed pattern gets a new id and one more analysis.
TEST(SparseMatrix, RebuiltPatternKeepsItsIdUnlessItChanged) {
  const int m = 10;
  SparseMatrix A;
  test::laplacian(A, m);
  const auto id = A.pattern_id();
  LinearSolverParams p;
  p.kind = LinearSolverKind::umfpack;
  auto s = make_linear_solver(p);
  const Eigen::VectorXd b = test::random_vector(A.rows());
  Eigen::VectorXd x;
  s->factorize(A);
  s->solve(b, x);
  test::laplacian(A, m, 1.0);  // same pattern built again
  EXPECT_EQ(A.pattern_id(), id);
  s->factorize(A);
  s->solve(b, x);
  EXPECT_LT(test::relative_residual(A, x, b), 1e-10);
  EXPECT_EQ(s->stats().symbolic_count, 1);
  // Extended by one entry (and its transpose): new id, one more analysis.
  SparsityBuilder ext(A);
  ext.add_entry(0, m * m - 1);
  ext.add_entry(m * m - 1, 0);
  EXPECT_TRUE(ext.build(A));
  EXPECT_NE(A.pattern_id(), id);
  test::fill_grid(A, m, 1.0, 0.0, 0.0);
  s->factorize(A);
  s->solve(b, x);
  EXPECT_EQ(s->stats().symbolic_count, 2);
  // Extending by entries already there changes nothing.
  const auto id2 = A.pattern_id();
  SparsityBuilder same(A);
  same.add_entry(0, 0);
  EXPECT_FALSE(same.build(A));
  EXPECT_EQ(A.pattern_id(), id2);
}

// SubmatrixMap: a field's own matrix added into a block of a larger one, and the identity case.
TEST(SubmatrixMap, AddsASubPatternIntoABlockAndIntoAnEqualPattern) {
  SparseMatrix M;
  tridiagonal(M, 4);
  for (int i = 0; i < 4; ++i) M.add_entry(i, i, 2.0 + i);
  M.add_entry(0, 1, -1.0);
  SparsityBuilder b(6, 7);
  b.add_pattern(M, 1, 3);
  b.add_entry(0, 0);
  SparseMatrix A;
  b.build(A);
  SubmatrixMap map;
  const MatrixBlock view(A, 1, 3, 4, 4);
  map.add(M.values(), M, 0.5, view);
  map.add(M.values(), M, 0.5, view);  // reuses the map
  const Eigen::MatrixXd D(A.eigen()), DM(M.eigen());
  EXPECT_EQ((D.block(1, 3, 4, 4) - DM).norm(), 0.0);
  SparseMatrix same;
  same.set_pattern(M.eigen());
  SubmatrixMap id_map;
  id_map.add(M.values(), M, 2.0, MatrixBlock(same));
  EXPECT_EQ((Eigen::MatrixXd(same.eigen()) - 2.0 * DM).norm(), 0.0);
}

}  // namespace
}  // namespace fsci::core

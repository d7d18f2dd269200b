// The fill-reducing orderings of the direct solvers (LinearSolverParams::ordering): every one
// solves the system to round-off and the analysis names the one it used; CHOLMOD's `auto` keeps
// the cheaper of AMD and nested dissection.
#include <gtest/gtest.h>

#include <utility>

#include "core/la/CholmodSolver.hpp"
#include "core/la/LinearSolver.hpp"
#include "solver_test_matrices.hpp"

namespace fsci::core {
namespace {

// 7-point Laplacian on an m^3 grid (supernodal in CHOLMOD from m ~ 16).
void laplacian_3d(SparseMatrix& A, int m) {
  const int n = m * m * m;
  auto id = [m](int i, int j, int k) { return i + m * (j + m * k); };
  SparsityBuilder b(n);
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const int p = id(i, j, k);
        b.add_entry(p, p);
        if (i + 1 < m) b.add_entry(id(i + 1, j, k), p), b.add_entry(p, id(i + 1, j, k));
        if (j + 1 < m) b.add_entry(id(i, j + 1, k), p), b.add_entry(p, id(i, j + 1, k));
        if (k + 1 < m) b.add_entry(id(i, j, k + 1), p), b.add_entry(p, id(i, j, k + 1));
      }
  b.build(A);
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const int p = id(i, j, k);
        A.add_entry(p, p, 6.0);
        const int nb[3] = {i + 1 < m ? id(i + 1, j, k) : -1, j + 1 < m ? id(i, j + 1, k) : -1,
                           k + 1 < m ? id(i, j, k + 1) : -1};
        for (int q : nb)
          if (q >= 0) A.add_entry(q, p, -1.0), A.add_entry(p, q, -1.0);
      }
  A.set_symmetric(true);
}

struct OrderingCase {
  LinearSolverKind kind;
  Ordering ordering;
  const char* used;  // the ordering the analysis reports ("" : any)
};

class Orderings : public ::testing::TestWithParam<OrderingCase> {};

TEST_P(Orderings, SolveToRoundOffAndNameTheOrderingUsed) {
  SparseMatrix A;
  laplacian_3d(A, 18);
  const Eigen::VectorXd b = test::random_vector(A.rows());
  LinearSolverParams p;
  p.kind = GetParam().kind;
  p.ordering = GetParam().ordering;
  auto s = make_linear_solver(p);
  s->factorize(A);
  Eigen::VectorXd x;
  s->solve(b, x);
  EXPECT_LT(test::relative_residual(A, x, b), 1e-10);
  if (*GetParam().used) {
    EXPECT_EQ(s->stats().ordering_used, GetParam().used);
  }
  EXPECT_GT(s->stats().factor_nonzeros, A.nonzeros() / 2);
  EXPECT_GT(s->stats().factor_flops, 0.0);
  EXPECT_GE(s->stats().symbolic_seconds, 0.0);
  EXPECT_GT(s->stats().numeric_seconds, 0.0);
  EXPECT_GT(s->stats().solve_seconds, 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    All, Orderings,
    ::testing::Values(OrderingCase{LinearSolverKind::cholmod, Ordering::amd, "amd"},
                      OrderingCase{LinearSolverKind::cholmod, Ordering::metis, "metis"},
                      OrderingCase{LinearSolverKind::cholmod, Ordering::nesdis, "nesdis"},
                      OrderingCase{LinearSolverKind::cholmod, Ordering::natural, "natural"},
                      OrderingCase{LinearSolverKind::cholmod, Ordering::best, ""},
                      OrderingCase{LinearSolverKind::cholmod, Ordering::automatic, ""},
                      OrderingCase{LinearSolverKind::umfpack, Ordering::amd, "amd"},
                      OrderingCase{LinearSolverKind::umfpack, Ordering::metis, "metis"},
                      OrderingCase{LinearSolverKind::umfpack, Ordering::nesdis, "metis"},
                      OrderingCase{LinearSolverKind::umfpack, Ordering::natural, "natural"},
                      OrderingCase{LinearSolverKind::umfpack, Ordering::automatic, "amd"}));

// On a 3D grid nested dissection needs fewer flops than minimum degree, and CHOLMOD's `auto`
// (AMD and NESDIS both tried) keeps the better of the two.
TEST(Orderings, AutoKeepsTheCheaperOfAmdAndNestedDissection) {
  SparseMatrix A;
  laplacian_3d(A, 18);
  auto flops = [&](Ordering o) {
    CholmodSolver s(o);
    s.factorize(A);
    return std::make_pair(s.stats().factor_flops, s.stats().ordering_used);
  };
  const auto amd = flops(Ordering::amd), nd = flops(Ordering::nesdis),
             automatic = flops(Ordering::automatic);
  EXPECT_LT(nd.first, amd.first);
  EXPECT_EQ(automatic.second, "nesdis");
  EXPECT_DOUBLE_EQ(automatic.first, nd.first);
}

}  // namespace
}  // namespace fsci::core

// The generic cell loop (core/fem/CellLoop.hpp): integration with a standard rule and with a
// per-cell (cut) rule, cell subsets, scatter by equation, by DOF, through a map and into a block
// at offsets, and the checked scatter naming the loop's caller.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <set>

#include "core/fem/CellDispatch.hpp"
#include "core/fem/CellLoop.hpp"
#include "core/fem/CellPattern.hpp"
#include "core/fem/Geometry.hpp"
#include "core/fem/Quadrature.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "core/mesh/generators/Structured.hpp"

namespace fsci::core {
namespace {

constexpr CellType T = CellType::quad4;
constexpr int D = 2, NN = 4;

struct Problem {
  Mesh mesh = make_rectangle(0, 0, 2, 1, 4, 2, T);  // 8 cells of 0.5 x 0.5
  DofMap dofs;
  Tabulation whole = tabulate(T, quadrature(T, 2));
  Problem() {
    dofs.add_field({"u", 1, NodeSubset::all});
    dofs.distribute(mesh);
    dofs.constrain(dofs.dof(0, 0, 0));  // node 0 has no equation
    dofs.number_equations();
  }
};

// Re_a += int N_a; Ke_ab += int grad N_a . grad N_b (the Laplacian).
auto laplace_kernel = [](const Cell<NN, D, NN>& cell, const Tabulation& rule, double* re,
                         double* ke) {
  double dN[NN * D];
  for (int q = 0; q < rule.num_points; ++q) {
    PointGeometry<D> g;
    compute_jacobian<D>(NN, cell.X, rule.gradients(q), g);
    physical_gradients<D>(NN, rule.gradients(q), g, dN);
    const double w = rule.weights[q] * g.detJ;
    for (int a = 0; a < NN; ++a) {
      re[a] += w * rule.values(q)[a];
      if (!ke) continue;
      for (int b = 0; b < NN; ++b)
        ke[a * NN + b] += w * (dN[a * D] * dN[b * D] + dN[a * D + 1] * dN[b * D + 1]);
    }
  }
};

TEST(CellLoop, StandardAndCutRulesIntegrateTheMeasure) {
  Problem p;
  const CellSource src(p.mesh.blocks[0], p.dofs, p.mesh.coords.data());
  Eigen::VectorXd r = Eigen::VectorXd::Zero(p.dofs.num_dofs());
  cell_loop<T, D, NN>(src, uniform_rule(p.whole), laplace_kernel,
                      CellTarget::vector_only(r.data(), ScatterBy::dof));
  EXPECT_NEAR(r.sum(), 2.0, 1e-14);  // the rectangle's area

  // A cut rule: the lower half of the reference square (eta < 0), 2 x 2 Gauss points.
  std::vector<double> xi, w;
  const double g = 1.0 / std::sqrt(3.0);
  for (double a : {-g, g})
    for (double b : {-g, g}) {
      xi.insert(xi.end(), {a, -0.5 + 0.5 * b});
      w.push_back(0.5);
    }
  const Tabulation half = tabulate(T, xi, w);
  const std::set<int> cut = {1, 2, 5};
  auto rules = [&](int c) -> const Tabulation& { return cut.count(c) ? half : p.whole; };
  r.setZero();
  cell_loop<T, D, NN>(src, rules, laplace_kernel,
                      CellTarget::vector_only(r.data(), ScatterBy::dof));
  EXPECT_NEAR(r.sum(), 2.0 - 3 * 0.125, 1e-14);

  // A subset: cells 0 and 7 only.
  const int only[2] = {0, 7};
  CellSource some = src;
  some.subset = only;
  r.setZero();
  cell_loop<T, D, NN>(some, uniform_rule(p.whole), laplace_kernel,
                      CellTarget::vector_only(r.data(), ScatterBy::dof));
  EXPECT_NEAR(r.sum(), 2 * 0.25, 1e-15);
}

TEST(CellLoop, ScatterByEquationIntoABlockEqualsTheOwnMatrix) {
  Problem p;
  const CellSource src(p.mesh.blocks[0], p.dofs, p.mesh.coords.data());
  const int n = p.dofs.num_equations(), off = 5;
  SparseMatrix K;
  build_pattern(p.mesh, p.dofs, K);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
  cell_loop<T, D, NN>(src, uniform_rule(p.whole), laplace_kernel,
                      CellTarget(MatrixBlock(K), ScatterBy::equation, r.data()));
  // The same into the (1, 1) block of a larger matrix.
  SparsityBuilder big_pattern(n + off + 2);
  big_pattern.add_pattern(K, off, off);
  big_pattern.add_entry(0, 0);
  SparseMatrix big;
  big_pattern.build(big);
  Eigen::VectorXd R = Eigen::VectorXd::Zero(n + off + 2);
  cell_loop<T, D, NN>(
      src, uniform_rule(p.whole), laplace_kernel,
      CellTarget(MatrixBlock(big, off, off, n, n), ScatterBy::equation, R.data() + off));
  const Eigen::MatrixXd Kd = Eigen::MatrixXd(K.eigen());
  Eigen::MatrixXd Bd = Eigen::MatrixXd(big.eigen());
  EXPECT_EQ((Bd.block(off, off, n, n) - Kd).cwiseAbs().maxCoeff(), 0.0);
  Bd.block(off, off, n, n).setZero();
  EXPECT_EQ(Bd.cwiseAbs().maxCoeff(), 0.0);  // nothing outside the block
  EXPECT_EQ((R.segment(off, n) - r).cwiseAbs().maxCoeff(), 0.0);
  // The constrained DOF's row and column are not in the equations: the Laplacian's rows still
  // sum to zero where no neighbour is constrained (row of the far corner node).
  const int far = p.dofs.equation(p.dofs.dof(0, p.mesh.num_nodes() - 1, 0));
  EXPECT_NEAR(Kd.row(far).sum(), 0.0, 1e-14);
}

TEST(CellLoop, ScatterByDofAndThroughAMap) {
  Problem p;
  const CellSource src(p.mesh.blocks[0], p.dofs, p.mesh.coords.data());
  const int n = p.dofs.num_dofs();
  SparsityBuilder by_dof(n);
  add_cell_couplings(by_dof, p.mesh.blocks[0], p.dofs, ScatterBy::dof);
  SparseMatrix A;
  by_dof.build(A);
  cell_loop<T, D, NN>(src, uniform_rule(p.whole), laplace_kernel,
                      CellTarget(MatrixBlock(A), ScatterBy::dof));
  // Reversed numbering through a map: M(map(i), map(j)) = A(i, j).
  std::vector<int> map(n);
  for (int i = 0; i < n; ++i) map[i] = n - 1 - i;
  SparsityBuilder mapped(n);
  for (int c = 0; c < p.mesh.blocks[0].num_cells(); ++c) {
    int gd[NN], m[NN];
    p.dofs.cell_dofs(p.mesh.blocks[0].cell(c), T, gd);
    for (int i = 0; i < NN; ++i) m[i] = map[gd[i]];
    mapped.add(m);
  }
  SparseMatrix M;
  mapped.build(M);
  CellTarget through_map(MatrixBlock(M), ScatterBy::map);
  through_map.map = map.data();
  cell_loop<T, D, NN>(src, uniform_rule(p.whole), laplace_kernel, through_map);
  const Eigen::MatrixXd Ad = Eigen::MatrixXd(A.eigen()), Md = Eigen::MatrixXd(M.eigen());
  EXPECT_EQ((Md.reverse() - Ad).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_NEAR(Ad.sum(), 0.0, 1e-13);  // all DOFs: the Laplacian annihilates constants
}

TEST(CellLoop, WrongInstantiationThrows) {
  Problem p;
  const CellSource src(p.mesh.blocks[0], p.dofs, p.mesh.coords.data());
  auto kernel = [](const auto&, const Tabulation&, double*, double*) {};
  EXPECT_THROW((cell_loop<CellType::tri3, 2, 3>(src, uniform_rule(p.whole), kernel, CellTarget{})),
               std::logic_error);
  EXPECT_THROW(dispatch_cell(
                   CellTypes<CellType::tri3>{}, T, [&]<CellType>() {}, "test"),
               std::invalid_argument);
}

void scatter_outside_pattern() {
  Problem p;
  // The pattern of cell 0 only; the loop adds every cell.
  SparsityBuilder b(p.dofs.num_equations());
  CellBlock first = p.mesh.blocks[0];
  first.connectivity.resize(NN);
  add_cell_couplings(b, first, p.dofs);
  SparseMatrix K;
  K.set_label("one-cell pattern");
  b.build(K);
  const CellSource src(p.mesh.blocks[0], p.dofs, p.mesh.coords.data());
  cell_loop<T, D, NN>(src, uniform_rule(p.whole), laplace_kernel,
                      CellTarget(MatrixBlock(K), ScatterBy::equation));
}

// Debug and sanitizer builds: the loop's scatter is checked and names this file as the caller.
TEST(CellLoopDeathTest, ScatterOutsideThePatternAbortsNamingTheCaller) {
  if (!kCheckedScatter) GTEST_SKIP() << "Release build: the scatter trusts the pattern";
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(scatter_outside_pattern(),
               "not in the pattern: entry \\(row [0-9]+, column [0-9]+\\) of one-cell pattern.*"
               "called from .*cell_loop_test.cpp");
}

}  // namespace
}  // namespace fsci::core

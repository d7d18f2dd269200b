// End-to-end proof of the core: -Laplace(u) = f on the unit square/cube with Dirichlet data on the
// whole boundary, u = sin(pi x) sin(pi y) (sin(pi z)), on smoothly distorted (non-affine)
// structured meshes, for every volume element type. Pipeline: make_structured_* -> DofMap
// (boundary DOFs constrained, their values in the solution vector) -> build_pattern + the generic
// cell loop with the small Poisson kernel below -> CHOLMOD -> L2 and H1-seminorm errors on three
// meshes. Expected (a priori estimates for Lagrange elements of order p on shape-regular,
// asymptotically affine meshes): L2 ~ h^(p+1), H1 ~ h^p; asserted within +-0.15 on the finest pair.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "core/fem/CellLoop.hpp"
#include "core/fem/CellPattern.hpp"
#include "core/fem/DofMap.hpp"
#include "core/fem/Geometry.hpp"
#include "core/fem/Quadrature.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "core/la/LinearSolver.hpp"
#include "core/mesh/Mesh.hpp"
#include "core/mesh/generators/Structured.hpp"

namespace fsci::core {
namespace {

constexpr double pi = std::numbers::pi;

template <int D>
double exact(const Eigen::Matrix<double, D, 1>& x) {
  double v = 1;
  for (int i = 0; i < D; ++i) v *= std::sin(pi * x[i]);
  return v;
}
template <int D>
Eigen::Matrix<double, D, 1> exact_grad(const Eigen::Matrix<double, D, 1>& x) {
  Eigen::Matrix<double, D, 1> g;
  for (int i = 0; i < D; ++i) {
    g[i] = pi * std::cos(pi * x[i]);
    for (int j = 0; j < D; ++j)
      if (j != i) g[i] *= std::sin(pi * x[j]);
  }
  return g;
}

// Smooth, orientation-preserving maps of the unit square/cube onto itself (each side stays on its
// plane), so the cells are curved and non-affine while the domain stays exact.
Mesh distorted_mesh(CellType t, int n) {
  StructuredParams p;
  p.type = t;
  p.n = {n, n, n};
  const double a = 0.06;
  if (cell_dim(t) == 2)
    return make_structured_2d(p, [a](double u, double v) {
      return std::array<double, 2>{u + a * std::sin(pi * u) * std::sin(2 * pi * v),
                                   v + a * std::sin(pi * v) * std::sin(2 * pi * u)};
    });
  return make_structured_3d(p, [a](double u, double v, double w) {
    return std::array<double, 3>{u + a * std::sin(pi * u) * std::sin(2 * pi * v + w),
                                 v + a * std::sin(pi * v) * std::sin(2 * pi * w + u),
                                 w + a * std::sin(pi * w) * std::sin(2 * pi * u + v)};
  });
}

struct Errors {
  double l2 = 0, h1 = 0;
};

template <CellType T>
Errors solve_poisson(int n) {
  constexpr int D = cell_dim(T), NN = cell_num_nodes(T), P = cell_order(T);
  using Vec = Eigen::Matrix<double, D, 1>;
  const Mesh mesh = distorted_mesh(T, n);
  EXPECT_TRUE(find_inverted_cells(mesh).empty());
  const CellBlock& block = mesh.blocks[0];

  DofMap dofs;
  dofs.add_field({"u", 1, NodeSubset::all});
  dofs.distribute(mesh);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(dofs.num_dofs());
  for (int node : extract_boundary(mesh).connectivity) {
    const int d = dofs.dof(0, node, 0);
    dofs.constrain(d);
    Vec x;
    for (int i = 0; i < D; ++i) x[i] = mesh.node(node)[i];
    u[d] = exact<D>(x);
  }
  dofs.number_equations();

  SparseMatrix K;
  build_pattern(mesh, dofs, K);
  K.set_symmetric(true);
  K.set_zero();
  Eigen::VectorXd r = Eigen::VectorXd::Zero(dofs.num_equations());

  // Kernel: r_a = int grad N_a . grad u_h - f N_a, K_ab = int grad N_a . grad N_b, with
  // f = D pi^2 u.
  const Tabulation tab = tabulate(T, quadrature(T, 2 * P + 2));
  // The generic cell loop gathers X and u_e and scatters by equation.
  CellSource src(block, dofs, mesh.coords.data());
  src.states[0] = &u;
  auto kernel = [&](const Cell<NN, D, NN>& cell, const Tabulation& rule, double* re, double* ke) {
    double dNdx[NN * D];
    PointGeometry<D> g;
    for (int q = 0; q < rule.num_points; ++q) {
      compute_jacobian<D>(NN, cell.X, rule.gradients(q), g);
      physical_gradients<D>(NN, rule.gradients(q), g, dNdx);
      const double w = rule.weights[q] * g.detJ;
      const double* N = rule.values(q);
      Vec x = Vec::Zero();
      for (int a = 0; a < NN; ++a)
        for (int i = 0; i < D; ++i) x[i] += N[a] * cell.X[a * D + i];
      const double f = D * pi * pi * exact<D>(x);
      for (int a = 0; a < NN; ++a) {
        re[a] -= w * f * N[a];
        for (int b = 0; b < NN; ++b) {
          double k = 0;
          for (int i = 0; i < D; ++i) k += dNdx[a * D + i] * dNdx[b * D + i];
          ke[a * NN + b] += w * k;
        }
      }
    }
    for (int a = 0; a < NN; ++a)
      for (int b = 0; b < NN; ++b) re[a] += ke[a * NN + b] * cell.values[0][b];
  };
  cell_loop<T, D, NN>(src, uniform_rule(tab), kernel,
                      CellTarget(MatrixBlock(K), ScatterBy::equation, r.data()));

  // Linear problem: one Newton step from the lifted initial guess solves it.
  auto solver = make_linear_solver({.kind = LinearSolverKind::cholmod});
  Eigen::VectorXd du;
  solver->factorize(K);
  solver->solve(-r, du);
  for (int d = 0; d < dofs.num_dofs(); ++d)
    if (dofs.equation(d) >= 0) u[d] += du[dofs.equation(d)];

  // Errors with a rule two degrees above the assembly rule.
  const Tabulation et = tabulate(T, quadrature(T, 2 * P + 4));
  Errors e;
  auto errors = [&](const Cell<NN, D, NN>& cell, const Tabulation& rule, double*, double*) {
    double dNdx[NN * D];
    PointGeometry<D> g;
    for (int q = 0; q < rule.num_points; ++q) {
      compute_jacobian<D>(NN, cell.X, rule.gradients(q), g);
      physical_gradients<D>(NN, rule.gradients(q), g, dNdx);
      const double* N = rule.values(q);
      Vec x = Vec::Zero(), gh = Vec::Zero();
      double uh = 0;
      for (int a = 0; a < NN; ++a) {
        const double ua = cell.values[0][a];
        uh += N[a] * ua;
        for (int i = 0; i < D; ++i) x[i] += N[a] * cell.X[a * D + i], gh[i] += dNdx[a * D + i] * ua;
      }
      const double w = rule.weights[q] * g.detJ;
      e.l2 += w * std::pow(uh - exact<D>(x), 2);
      e.h1 += w * (gh - exact_grad<D>(x)).squaredNorm();
    }
  };
  cell_loop<T, D, NN>(src, uniform_rule(et), errors, CellTarget{});
  e.l2 = std::sqrt(e.l2), e.h1 = std::sqrt(e.h1);
  return e;
}

template <CellType T>
void check_rates(std::array<int, 3> sizes) {
  constexpr int P = cell_order(T);
  Errors e[3];
  for (int k = 0; k < 3; ++k) e[k] = solve_poisson<T>(sizes[k]);
  const double ratio = static_cast<double>(sizes[2]) / sizes[1];
  const double rate_l2 = std::log(e[1].l2 / e[2].l2) / std::log(ratio);
  const double rate_h1 = std::log(e[1].h1 / e[2].h1) / std::log(ratio);
  const double rate_l2_coarse = std::log(e[0].l2 / e[1].l2) / std::log(double(sizes[1]) / sizes[0]);
  std::printf(
      "%-6s n=%2d,%2d,%2d  L2 %.3e %.3e %.3e (rates %.3f %.3f)  H1 %.3e %.3e %.3e (rate %.3f)\n",
      std::string(cell_name(T)).c_str(), sizes[0], sizes[1], sizes[2], e[0].l2, e[1].l2, e[2].l2,
      rate_l2_coarse, rate_l2, e[0].h1, e[1].h1, e[2].h1, rate_h1);
  EXPECT_NEAR(rate_l2, P + 1, 0.15) << cell_name(T);
  EXPECT_NEAR(rate_h1, P, 0.15) << cell_name(T);
  EXPECT_LT(e[2].l2, e[1].l2);
}

TEST(PoissonMMS, Tri3) {
  check_rates<CellType::tri3>({4, 8, 16});
}
TEST(PoissonMMS, Tri6) {
  check_rates<CellType::tri6>({4, 8, 16});
}
TEST(PoissonMMS, Quad4) {
  check_rates<CellType::quad4>({4, 8, 16});
}
TEST(PoissonMMS, Quad8) {
  check_rates<CellType::quad8>({4, 8, 16});
}
TEST(PoissonMMS, Quad9) {
  check_rates<CellType::quad9>({4, 8, 16});
}
TEST(PoissonMMS, Tet4) {
  check_rates<CellType::tet4>({4, 8, 16});
}
TEST(PoissonMMS, Tet10) {
  check_rates<CellType::tet10>({3, 6, 12});
}
TEST(PoissonMMS, Hex8) {
  check_rates<CellType::hex8>({4, 8, 16});
}
TEST(PoissonMMS, Hex20) {
  check_rates<CellType::hex20>({3, 6, 12});
}
TEST(PoissonMMS, Hex27) {
  check_rates<CellType::hex27>({3, 6, 12});
}

}  // namespace
}  // namespace fsci::core

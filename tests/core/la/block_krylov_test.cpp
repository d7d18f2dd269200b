// Block systems solved three ways: two Poisson subdomains glued at an interface, assembled by the
// generic cell loop into one BlockMatrix (the right subdomain's interface DOFs scattered through
// a map onto the left's), solved by one factorization (UMFPACK), by block-preconditioned GMRES
// (block Gauss-Seidel and block Jacobi), and by a partitioned Dirichlet-Neumann fixed point.
// All three must agree: the monolithic system is the fixed point's limit.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/fem/CellLoop.hpp"
#include "core/fem/CellPattern.hpp"
#include "core/fem/Geometry.hpp"
#include "core/fem/Quadrature.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "core/la/BlockKrylovSolver.hpp"
#include "core/la/BlockSystem.hpp"
#include "core/mesh/generators/Structured.hpp"

namespace fsci::core {
namespace {

constexpr CellType T = CellType::quad4;
constexpr int D = 2, NN = 4;

// -Laplace(u) = 1 with u = 0 on the outer boundary of [0, 3] x [0, 1], split at x = 1 into two
// unequal subdomains (so the Dirichlet-Neumann iteration is not exact after one step); each keeps
// its interface (x = 1) DOFs free.
struct Subdomain {
  Mesh mesh;
  DofMap dofs;
  std::vector<int> interface;  // nodes on x = 1 (not on y = 0, 1), sorted by y
  Subdomain(double x0, double x1, int nx, int ny) : mesh(make_rectangle(x0, 0, x1, 1, nx, ny, T)) {
    dofs.add_field({"u", 1, NodeSubset::all});
    dofs.distribute(mesh);
    for (int node : extract_boundary(mesh).connectivity) {
      const double* x = mesh.node(node);
      const bool on_interface = std::abs(x[0] - 1) < 1e-12 && x[1] > 1e-12 && x[1] < 1 - 1e-12;
      if (!on_interface) dofs.constrain(dofs.dof(0, node, 0));
    }
    dofs.number_equations();
    for (int node = 0; node < mesh.num_nodes(); ++node) {
      const double* x = mesh.node(node);
      if (std::abs(x[0] - 1) < 1e-12 && x[1] > 1e-12 && x[1] < 1 - 1e-12) interface.push_back(node);
    }
    std::sort(interface.begin(), interface.end(),
              [&](int a, int b) { return mesh.node(a)[1] < mesh.node(b)[1]; });
  }
  CellSource source() const { return CellSource(mesh.blocks[0], dofs, mesh.coords.data()); }
};

// r_a = -int N_a (the load), K_ab = int grad N_a . grad N_b.
auto poisson = [](const Cell<NN, D, NN>& cell, const Tabulation& rule, double* re, double* ke) {
  double dN[NN * D];
  for (int q = 0; q < rule.num_points; ++q) {
    PointGeometry<D> g;
    compute_jacobian<D>(NN, cell.X, rule.gradients(q), g);
    physical_gradients<D>(NN, rule.gradients(q), g, dN);
    const double w = rule.weights[q] * g.detJ;
    for (int a = 0; a < NN; ++a) {
      re[a] -= w * rule.values(q)[a];
      for (int b = 0; b < NN; ++b)
        ke[a * NN + b] += w * (dN[a * D] * dN[b * D] + dN[a * D + 1] * dN[b * D + 1]);
    }
  }
};

struct Glued {
  Subdomain left{0.0, 1.0, 8, 8}, right{1.0, 3.0, 16, 8};
  Tabulation tab = tabulate(T, quadrature(T, 2));
  BlockLayout layout;
  std::vector<int> map_left, map_right;  // global DOF -> row of the monolithic system
  Glued() {
    const int nl = left.dofs.num_equations();
    std::vector<int> iface_eq(right.mesh.num_nodes(), -1);  // right node -> left equation
    for (size_t k = 0; k < right.interface.size(); ++k)
      iface_eq[right.interface[k]] = left.dofs.equation(left.dofs.dof(0, left.interface[k], 0));
    map_left.resize(left.dofs.num_dofs());
    for (int d = 0; d < left.dofs.num_dofs(); ++d) map_left[d] = left.dofs.equation(d);
    map_right.assign(right.dofs.num_dofs(), -1);
    int next = 0;
    for (int node = 0; node < right.mesh.num_nodes(); ++node) {
      const int d = right.dofs.dof(0, node, 0);
      if (right.dofs.equation(d) < 0) continue;
      map_right[d] = iface_eq[node] >= 0 ? iface_eq[node] : nl + next++;
    }
    layout.add("left", nl);
    layout.add("right", next);
  }
  // The glued system: both subdomains' cells scattered through their maps.
  void assemble(BlockMatrix& A, Eigen::VectorXd& b) const {
    const Subdomain* sub[2] = {&left, &right};
    const std::vector<int>* maps[2] = {&map_left, &map_right};
    // A cell next to the interface couples both blocks: the pattern in the global numbering.
    SparsityBuilder pattern(layout.total());
    for (int s = 0; s < 2; ++s) {
      const CellBlock& cells = sub[s]->mesh.blocks[0];
      for (int c = 0; c < cells.num_cells(); ++c) {
        int gd[NN], rows[NN];
        sub[s]->dofs.cell_dofs(cells.cell(c), T, gd);
        for (int i = 0; i < NN; ++i) rows[i] = (*maps[s])[gd[i]];
        pattern.add(rows);
      }
    }
    pattern.build(A.matrix());
    A.set_zero();
    Eigen::VectorXd r = Eigen::VectorXd::Zero(layout.total());
    for (int s = 0; s < 2; ++s) {
      CellTarget t(MatrixBlock(A.matrix()), ScatterBy::map, r.data(), ScatterBy::map);
      t.map = maps[s]->data();
      cell_loop<T, D, NN>(sub[s]->source(), uniform_rule(tab), poisson, t);
    }
    b = -r;  // u = 0 start: K u = -r
  }
};

TEST(BlockKrylov, GluedPoissonBlockGmresEqualsOneFactorization) {
  Glued g;
  BlockMatrix A(g.layout, "glued Poisson");
  Eigen::VectorXd b;
  g.assemble(A, b);
  A.matrix().set_symmetric(true);

  Eigen::VectorXd x_direct, x_gs, x_jacobi;
  auto direct = make_linear_solver({.kind = LinearSolverKind::umfpack});
  direct->factorize(A.matrix());
  direct->solve(b, x_direct);

  BlockKrylovParams p;
  p.tolerance = 1e-12;
  BlockKrylovSolver gs(g.layout, p);
  gs.factorize(A.matrix());
  gs.solve(b, x_gs);
  p.preconditioner = BlockPreconditionerKind::jacobi;
  BlockKrylovSolver jacobi(g.layout, p);
  jacobi.factorize(A.matrix());
  jacobi.solve(b, x_jacobi);

  const double scale = x_direct.lpNorm<Eigen::Infinity>();
  EXPECT_GT(scale, 0.05);  // max of u for -Laplace u = 1 on 3 x 1: below 1/8 (the 1D value)
  EXPECT_LT((x_gs - x_direct).lpNorm<Eigen::Infinity>(), 1e-10 * scale);
  EXPECT_LT((x_jacobi - x_direct).lpNorm<Eigen::Infinity>(), 1e-10 * scale);
  const int it_gs = gs.stats().last_iterations, it_j = jacobi.stats().last_iterations;
  std::printf("block GMRES iterations: Gauss-Seidel %d, Jacobi %d (%d unknowns)\n", it_gs, it_j,
              g.layout.total());
  // The blocks couple only through the interface (7 unknowns): the Krylov space of the
  // preconditioned operator has about that dimension, and Gauss-Seidel needs fewer.
  EXPECT_LE(it_gs, 10);
  EXPECT_LT(it_gs, it_j);

  // Same pattern, new values: no new analysis of the blocks.
  A.matrix().eigen() *= 2.0;
  gs.factorize(A.matrix());
  gs.solve(b, x_gs);
  EXPECT_LT((2.0 * x_gs - x_direct).lpNorm<Eigen::Infinity>(), 1e-10 * scale);
  EXPECT_EQ(gs.stats().symbolic_count, 1);
  EXPECT_EQ(gs.stats().numeric_count, 2);
  for (int i = 0; i < 2; ++i) EXPECT_EQ(gs.block_solver(i).stats().symbolic_count, 1);
}

// Partitioned: the right subdomain takes the interface values (Dirichlet), the left takes the
// right's interface reaction (Neumann); relaxed fixed point on the interface values.
TEST(BlockKrylov, MonolithicSolveEqualsThePartitionedFixedPoint) {
  Glued g;
  BlockMatrix A(g.layout, "glued Poisson");
  Eigen::VectorXd b, x_mono;
  g.assemble(A, b);
  auto direct = make_linear_solver({.kind = LinearSolverKind::umfpack});
  direct->factorize(A.matrix());
  direct->solve(b, x_mono);

  // Each subdomain over all its DOFs (by DOF), dense: small.
  auto all_dofs = [&](const Subdomain& s, Eigen::MatrixXd& K, Eigen::VectorXd& r) {
    const int n = s.dofs.num_dofs();
    SparsityBuilder pb(n);
    add_cell_couplings(pb, s.mesh.blocks[0], s.dofs, ScatterBy::dof);
    SparseMatrix Ks;
    pb.build(Ks);
    r = Eigen::VectorXd::Zero(n);
    cell_loop<T, D, NN>(s.source(), uniform_rule(g.tab), poisson,
                        CellTarget(MatrixBlock(Ks), ScatterBy::dof, r.data(), ScatterBy::dof));
    K = Eigen::MatrixXd(Ks.eigen());
  };
  Eigen::MatrixXd KL, KR;
  Eigen::VectorXd rL, rR;  // r = K u - f at u = 0: -f
  all_dofs(g.left, KL, rL);
  all_dofs(g.right, KR, rR);
  const int ni = static_cast<int>(g.left.interface.size());
  std::vector<int> dl(ni), dr(ni);
  for (int k = 0; k < ni; ++k) {
    dl[k] = g.left.dofs.dof(0, g.left.interface[k], 0);
    dr[k] = g.right.dofs.dof(0, g.right.interface[k], 0);
  }
  // Free DOFs of each solve: left all its equations; right without the interface.
  auto free_of = [](const Subdomain& s, const std::vector<int>& also_fixed) {
    std::vector<int> f;
    for (int d = 0; d < s.dofs.num_dofs(); ++d)
      if (s.dofs.equation(d) >= 0 &&
          std::find(also_fixed.begin(), also_fixed.end(), d) == also_fixed.end())
        f.push_back(d);
    return f;
  };
  const std::vector<int> fl = free_of(g.left, {}), fr = free_of(g.right, dr);
  auto sub = [](const Eigen::MatrixXd& K, const std::vector<int>& r, const std::vector<int>& c) {
    Eigen::MatrixXd S(r.size(), c.size());
    for (size_t i = 0; i < r.size(); ++i)
      for (size_t j = 0; j < c.size(); ++j) S(i, j) = K(r[i], c[j]);
    return S;
  };
  const Eigen::PartialPivLU<Eigen::MatrixXd> luL(sub(KL, fl, fl)), luR(sub(KR, fr, fr));
  Eigen::VectorXd uL = Eigen::VectorXd::Zero(KL.rows()), uR = Eigen::VectorXd::Zero(KR.rows());
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(ni);  // interface values
  const double omega = 0.5;
  int its = 0;
  double change = 1;
  for (; its < 50 && change > 1e-13; ++its) {
    // Right, Dirichlet: u_R(interface) = lambda.
    for (int k = 0; k < ni; ++k) uR[dr[k]] = lambda[k];
    Eigen::VectorXd rhs(fr.size());
    for (size_t i = 0; i < fr.size(); ++i) rhs[i] = -rR[fr[i]] - KR.row(fr[i]).dot(uR);
    const Eigen::VectorXd du = luR.solve(rhs);
    for (size_t i = 0; i < fr.size(); ++i) uR[fr[i]] += du[i];
    // Its reaction on the interface enters the left's interface rows (Neumann).
    Eigen::VectorXd rhsL(fl.size());
    for (size_t i = 0; i < fl.size(); ++i) rhsL[i] = -rL[fl[i]];
    for (int k = 0; k < ni; ++k) {
      const double reaction = KR.row(dr[k]).dot(uR) + rR[dr[k]];
      const auto at = std::find(fl.begin(), fl.end(), dl[k]) - fl.begin();
      rhsL[at] -= reaction;
    }
    const Eigen::VectorXd ul = luL.solve(rhsL);
    for (size_t i = 0; i < fl.size(); ++i) uL[fl[i]] = ul[i];
    Eigen::VectorXd next(ni);
    for (int k = 0; k < ni; ++k) next[k] = omega * uL[dl[k]] + (1 - omega) * lambda[k];
    change = (next - lambda).lpNorm<Eigen::Infinity>();
    lambda = next;
  }
  std::printf("Dirichlet-Neumann fixed point: %d iterations\n", its);
  EXPECT_LT(its, 50);
  // Compare every DOF of both subdomains with the monolithic solution.
  double diff = 0;
  for (int d = 0; d < g.left.dofs.num_dofs(); ++d)
    if (g.map_left[d] >= 0) diff = std::max(diff, std::abs(uL[d] - x_mono[g.map_left[d]]));
  for (int d = 0; d < g.right.dofs.num_dofs(); ++d)
    if (g.map_right[d] >= 0) diff = std::max(diff, std::abs(uR[d] - x_mono[g.map_right[d]]));
  EXPECT_LT(diff, 1e-11);
}

TEST(BlockKrylov, RejectsAnIterativeBlockSolver) {
  BlockLayout L;
  L.add("a", 2);
  BlockKrylovParams p;
  p.block_solver = LinearSolverKind::gmres;
  EXPECT_THROW(BlockKrylovSolver(L, p), std::invalid_argument);
}

}  // namespace
}  // namespace fsci::core

#include "fluid/ale/MeshMotion.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/fem/Assembler.hpp"
#include "core/fem/Geometry.hpp"
#include "core/fem/Quadrature.hpp"
#include "core/fem/ShapeFunctions.hpp"
#include "core/log/Log.hpp"

namespace fsci::fluid {

namespace {

template <int D>
void gather(const core::Mesh& m, std::span<const int> nodes, std::vector<double>& X) {
  X.resize(nodes.size() * D);
  for (size_t a = 0; a < nodes.size(); ++a)
    for (int i = 0; i < D; ++i) X[a * D + i] = m.node(nodes[a])[i];
}

// Mean cell Jacobian determinant at the cell centres (the stiffening's reference J).
template <int D>
double mean_jacobian(const core::Mesh& mesh) {
  double sum = 0;
  int count = 0;
  std::vector<double> X;
  for (const auto& b : mesh.blocks) {
    const auto& rule = core::quadrature(b.type, 1);
    const core::Tabulation tab = core::tabulate(b.type, rule);
    for (int c = 0; c < b.num_cells(); ++c) {
      gather<D>(mesh, b.cell(c), X);
      core::PointGeometry<D> g;
      core::compute_jacobian<D>(b.nodes_per_cell(), X.data(), tab.gradients(0), g);
      sum += std::abs(g.detJ);
      ++count;
    }
  }
  return count ? sum / count : 1.0;
}

template <int D>
void assemble(const core::Mesh& mesh, const core::DofMap& dofs, const MeshMotionParams& p,
              core::SparseMatrix& K, std::vector<Eigen::Triplet<double>>& coupling,
              const std::vector<int>& interface_column, const std::vector<int>& iface_nodes) {
  const double nu = p.poisson;
  const double lambda0 = nu / ((1 + nu) * (1 - 2 * nu)), mu0 = 1.0 / (2 * (1 + nu));
  const double Jref = mean_jacobian<D>(mesh);
  std::vector<double> X, dN;
  for (const auto& b : mesh.blocks) {
    const int nn = b.nodes_per_cell(), n = nn * D;
    const auto& rule = core::quadrature(b.type, 2 * core::cell_order(b.type));
    const core::Tabulation tab = core::tabulate(b.type, rule);
    core::ElementSystem::RowMatrix Ke(n, n);
    std::vector<int> gd(n), eq(n);
    dN.resize(static_cast<size_t>(nn) * D);
    for (int c = 0; c < b.num_cells(); ++c) {
      gather<D>(mesh, b.cell(c), X);
      Ke.setZero();
      for (int q = 0; q < tab.num_points; ++q) {
        core::PointGeometry<D> g;
        core::compute_jacobian<D>(nn, X.data(), tab.gradients(q), g);
        core::physical_gradients<D>(nn, tab.gradients(q), g, dN.data());
        double s = std::pow(Jref / std::abs(g.detJ), p.jacobian_stiffening);
        if (p.distance_stiffening > 0 && !iface_nodes.empty()) {
          double xq[3] = {0, 0, 0};
          const double* Nq = tab.values(q);
          for (int a = 0; a < nn; ++a)
            for (int i = 0; i < D; ++i) xq[i] += Nq[a] * X[a * D + i];
          double dmin = 1e300;
          for (int n : iface_nodes) {
            double d2 = 0;
            for (int i = 0; i < D; ++i) d2 += (mesh.node(n)[i] - xq[i]) * (mesh.node(n)[i] - xq[i]);
            dmin = std::min(dmin, d2);
          }
          const double h = std::pow(Jref, 1.0 / D);
          s *= std::pow(h / std::max(std::sqrt(dmin), 1e-3 * h), p.distance_stiffening);
        }
        const double w = tab.weights[q] * std::abs(g.detJ), lam = s * lambda0, mu = s * mu0;
        for (int a = 0; a < nn; ++a)
          for (int bb = 0; bb < nn; ++bb) {
            double dd = 0;
            for (int k = 0; k < D; ++k) dd += dN[a * D + k] * dN[bb * D + k];
            for (int i = 0; i < D; ++i)
              for (int j = 0; j < D; ++j)
                Ke(a * D + i, bb * D + j) +=
                    w * (lam * dN[a * D + i] * dN[bb * D + j] +
                         mu * dN[a * D + j] * dN[bb * D + i] + (i == j ? mu * dd : 0.0));
          }
      }
      dofs.cell_dofs(b.cell(c), b.type, gd.data());
      for (int k = 0; k < n; ++k) eq[k] = dofs.equation(gd[k]);
      K.add(eq, Ke.data());
      for (int r = 0; r < n; ++r) {
        if (eq[r] < 0) continue;
        for (int k = 0; k < n; ++k)
          if (interface_column[gd[k]] >= 0)
            coupling.emplace_back(eq[r], interface_column[gd[k]], Ke(r, k));
      }
    }
  }
}

template <int D>
double min_ratio(const core::Mesh& mesh, const Eigen::VectorXd& d, std::pair<int, int>* worst) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> X, x;
  for (int bi = 0; bi < static_cast<int>(mesh.blocks.size()); ++bi) {
    const auto& b = mesh.blocks[bi];
    const int nn = b.nodes_per_cell();
    // Nodes and quadrature points: a quadratic cell can fold between its nodes.
    const auto ref = core::cell_reference_nodes(b.type);
    std::vector<double> xi;
    for (int a = 0; a < nn; ++a)
      for (int i = 0; i < D; ++i) xi.push_back(ref[3 * a + i]);
    const auto& rule = core::quadrature(b.type, 2 * core::cell_order(b.type));
    for (int q = 0; q < rule.size(); ++q)
      for (int i = 0; i < D; ++i) xi.push_back(rule.point(q)[i]);
    const int np = static_cast<int>(xi.size()) / D;
    const core::Tabulation tab = core::tabulate(b.type, xi, std::vector<double>(np, 1.0));
    for (int c = 0; c < b.num_cells(); ++c) {
      auto nodes = b.cell(c);
      gather<D>(mesh, nodes, X);
      x = X;
      for (int a = 0; a < nn; ++a)
        for (int i = 0; i < D; ++i) x[a * D + i] += d[nodes[a] * D + i];
      for (int q = 0; q < np; ++q) {
        core::PointGeometry<D> g0, g;
        core::compute_jacobian<D>(nn, X.data(), tab.gradients(q), g0);
        core::compute_jacobian<D>(nn, x.data(), tab.gradients(q), g);
        const double r = g.detJ / g0.detJ;
        if (!(r >= best)) {
          best = std::isnan(r) ? -std::numeric_limits<double>::infinity() : r;
          if (worst) *worst = {bi, c};
        }
      }
    }
  }
  return best;
}

}  // namespace

MeshMotion::MeshMotion(const core::Mesh& mesh, const std::vector<int>& interface_nodes,
                       const MeshMotionParams& p)
    : mesh_(mesh), dim_(mesh.dim), interface_nodes_(interface_nodes) {
  if (!(p.poisson > -1.0 && p.poisson < 0.5))
    throw std::invalid_argument("MeshMotion: poisson must lie in (-1, 0.5)");
  dofs_.add_field({"mesh_displacement", dim_, core::NodeSubset::all});
  dofs_.distribute(mesh);
  const core::CellBlock boundary = core::extract_boundary(mesh);
  for (int n : boundary.connectivity)
    for (int i = 0; i < dim_; ++i) dofs_.constrain(dofs_.dof(0, n, i));
  for (int n : interface_nodes_)
    for (int i = 0; i < dim_; ++i) dofs_.constrain(dofs_.dof(0, n, i));
  dofs_.number_equations();
  std::vector<int> column(dofs_.num_dofs(), -1);
  for (size_t k = 0; k < interface_nodes_.size(); ++k)
    for (int i = 0; i < dim_; ++i)
      column[dofs_.dof(0, interface_nodes_[k], i)] = static_cast<int>(k) * dim_ + i;
  core::build_pattern(mesh, dofs_, K_);
  K_.set_symmetric(true);
  std::vector<Eigen::Triplet<double>> coupling;
  if (dim_ == 2)
    assemble<2>(mesh, dofs_, p, K_, coupling, column, interface_nodes_);
  else
    assemble<3>(mesh, dofs_, p, K_, coupling, column, interface_nodes_);
  K_ig_.resize(dofs_.num_equations(), static_cast<int>(interface_nodes_.size()) * dim_);
  K_ig_.setFromTriplets(coupling.begin(), coupling.end());
  core::LinearSolverParams lp;
  lp.kind = core::LinearSolverKind::cholmod;
  solver_ = core::make_linear_solver(lp);
  if (dofs_.num_equations() > 0) solver_->factorize(K_);
  core::logger("fluid.ale")
      ->info(
          "mesh motion: pseudo-elastic (nu = {}, stiffening by distance beta = {}, by Jacobian "
          "chi = {}), {} interior equations, {} interface nodes",
          p.poisson, p.distance_stiffening, p.jacobian_stiffening, dofs_.num_equations(),
          interface_nodes_.size());
}

MeshMotion::~MeshMotion() = default;

void MeshMotion::solve(const Eigen::Matrix3Xd& dg, Eigen::VectorXd& d) {
  const auto ni = static_cast<Eigen::Index>(interface_nodes_.size());
  if (dg.cols() != ni)
    throw std::invalid_argument("MeshMotion::solve: " + std::to_string(dg.cols()) +
                                " interface displacements for " + std::to_string(ni) + " nodes");
  Eigen::VectorXd g(ni * dim_);
  for (Eigen::Index k = 0; k < ni; ++k)
    for (int i = 0; i < dim_; ++i) g[k * dim_ + i] = dg(i, k);
  d.setZero(dofs_.num_dofs());
  for (Eigen::Index k = 0; k < ni; ++k)
    for (int i = 0; i < dim_; ++i) d[dofs_.dof(0, interface_nodes_[k], i)] = g[k * dim_ + i];
  if (dofs_.num_equations() == 0) return;
  rhs_ = -(K_ig_ * g);
  solver_->solve(rhs_, sol_);
  for (int dof = 0; dof < dofs_.num_dofs(); ++dof) {
    const int e = dofs_.equation(dof);
    if (e >= 0) d[dof] = sol_[e];
  }
}

double min_jacobian_ratio(const core::Mesh& reference, const Eigen::VectorXd& d,
                          std::pair<int, int>* worst) {
  return reference.dim == 2 ? min_ratio<2>(reference, d, worst) : min_ratio<3>(reference, d, worst);
}

}  // namespace fsci::fluid

#include "fluid/ale/MeshMotion.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/fem/CellDispatch.hpp"
#include "core/fem/CellLoop.hpp"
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

// The pseudo-elastic stiffness of one cell (row-major ND x ND into Ke), scaled per quadrature
// point by the Jacobian stiffening (J_ref / |J|)^chi and the distance stiffening
// (h / d_interface)^beta.
template <core::CellType T, int D>
struct PseudoElasticKernel {
  static constexpr int NN = core::cell_num_nodes(T), ND = NN * D;
  const core::Mesh& mesh;
  const MeshMotionParams& p;
  const std::vector<int>& iface_nodes;
  double Jref, lambda0, mu0;

  void operator()(const core::Cell<NN, D, ND>& cell, const core::Tabulation& tab, double*,
                  double* Ke) const {
    double dN[NN * D];
    for (int q = 0; q < tab.num_points; ++q) {
      core::PointGeometry<D> g;
      core::compute_jacobian<D>(NN, cell.X, tab.gradients(q), g);
      core::physical_gradients<D>(NN, tab.gradients(q), g, dN);
      double s = std::pow(Jref / std::abs(g.detJ), p.jacobian_stiffening);
      if (p.distance_stiffening > 0 && !iface_nodes.empty()) {
        double xq[3] = {0, 0, 0};
        const double* Nq = tab.values(q);
        for (int a = 0; a < NN; ++a)
          for (int i = 0; i < D; ++i) xq[i] += Nq[a] * cell.X[a * D + i];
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
      for (int a = 0; a < NN; ++a)
        for (int bb = 0; bb < NN; ++bb) {
          double dd = 0;
          for (int k = 0; k < D; ++k) dd += dN[a * D + k] * dN[bb * D + k];
          for (int i = 0; i < D; ++i)
            for (int j = 0; j < D; ++j)
              Ke[(a * D + i) * ND + bb * D + j] +=
                  w * (lam * dN[a * D + i] * dN[bb * D + j] + mu * dN[a * D + j] * dN[bb * D + i] +
                       (i == j ? mu * dd : 0.0));
        }
    }
  }
};

// K over the interior equations (core's cell loop scatters it) and, as triplets, the interior
// rows' coupling to the prescribed interface displacements (columns: interface_column).
template <int D>
void assemble(const core::Mesh& mesh, const core::DofMap& dofs, const MeshMotionParams& p,
              core::SparseMatrix& K, std::vector<Eigen::Triplet<double>>& coupling,
              const std::vector<int>& interface_column, const std::vector<int>& iface_nodes) {
  const double nu = p.poisson;
  const double lambda0 = nu / ((1 + nu) * (1 - 2 * nu)), mu0 = 1.0 / (2 * (1 + nu));
  const double Jref = mean_jacobian<D>(mesh);
  const core::CellTarget target(core::MatrixBlock(K), core::ScatterBy::equation);
  for (const auto& b : mesh.blocks) {
    core::dispatch_cell(
        core::volume_cell_types, b.type,
        [&]<core::CellType T>() {
          if constexpr (core::cell_dim(T) != D) {
            throw std::invalid_argument("mesh motion: a " + std::string(core::cell_name(T)) +
                                        " cell in a " + std::to_string(D) + "D mesh");
          } else {
            using Kernel = PseudoElasticKernel<T, D>;
            constexpr int ND = Kernel::ND;
            const Kernel k{mesh, p, iface_nodes, Jref, lambda0, mu0};
            const core::Tabulation tab =
                core::tabulate(T, core::quadrature(T, 2 * core::cell_order(T)));
            // The kernel, then the couplings of the cell's free rows to interface columns.
            auto with_coupling = [&](const core::Cell<Kernel::NN, D, ND>& cell,
                                     const core::Tabulation& rule, double* Re, double* Ke) {
              k(cell, rule, Re, Ke);
              for (int r = 0; r < ND; ++r) {
                if (cell.eqs[r] < 0) continue;
                for (int c = 0; c < ND; ++c)
                  if (interface_column[cell.dofs[c]] >= 0)
                    coupling.emplace_back(cell.eqs[r], interface_column[cell.dofs[c]],
                                          Ke[r * ND + c]);
              }
            };
            core::CellSource src(b, dofs, mesh.coords.data());
            core::cell_loop<T, D, ND>(src, core::uniform_rule(tab), with_coupling, target);
          }
        },
        "mesh motion");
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

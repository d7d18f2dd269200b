#include "fluid/FluidAssembler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/fem/CellLoop.hpp"
#include "core/fem/Quadrature.hpp"
#include "fluid/FluidCellTypes.hpp"
#include "fluid/NavierStokesElement.hpp"
#include "fluid/StaticCondensation.hpp"

namespace fsci::fluid {

using core::CellType;

core::CellType pressure_cell_type(ElementTechnology tech, CellType velocity) {
  return tech == ElementTechnology::taylor_hood ? core::linear_cell_type(velocity) : velocity;
}

bool supports_cell_type(ElementTechnology tech, CellType t, std::string* why) {
  const bool serendipity = t == CellType::quad8 || t == CellType::hex20;
  if (serendipity) {
    if (why) *why = "serendipity cells (quad8, hex20) are not supported; use quad9 or hex27";
    return false;
  }
  if (core::cell_dim(t) < 2) {
    if (why) *why = "the fluid needs 2D or 3D volume cells";
    return false;
  }
  if (tech == ElementTechnology::taylor_hood && core::cell_order(t) != 2) {
    if (why) *why = "taylor-hood needs quadratic velocity cells (tri6, quad9, tet10, hex27)";
    return false;
  }
  return true;
}

namespace {

template <class F>
void dispatch(ElementTechnology tech, CellType t, F&& f) {
  dispatch_fluid_cell(tech, t, f,
                      tech == ElementTechnology::taylor_hood ? "fluid (taylor-hood)" : "fluid");
}

}  // namespace

FluidAssembler::FluidAssembler(const core::Mesh& mesh, const core::DofMap& dofs,
                               ElementTechnology tech, int quadrature_degree)
    : mesh_(mesh), dofs_(dofs), tech_(tech) {
  int order = 1;
  for (const auto& b : mesh.blocks) order = std::max(order, core::cell_order(b.type));
  // 2p+1 integrates the convective term of affine cells exactly on tensor cells (per variable).
  degree_ = quadrature_degree > 0 ? quadrature_degree : 2 * order + 1;
  tabs_.resize(mesh.blocks.size());
  for (size_t b = 0; b < mesh.blocks.size(); ++b) {
    const CellType tu = mesh.blocks[b].type;
    const auto& rule = core::quadrature(tu, degree_);
    tabs_[b].u = core::tabulate(tu, rule, /*with_hessians=*/true);
    tabs_[b].p = core::tabulate(pressure_cell_type(tech, tu), rule, false);
  }
  for (const auto& [name, fs] : mesh.face_sets) {
    if (face_tabs_.count(fs.type) || core::cell_dim(fs.type) != mesh.dim - 1) continue;
    face_tabs_[fs.type] = core::tabulate(fs.type, core::quadrature(fs.type, degree_), false);
  }
}

template <CellType TU, CellType TP, class Post>
void FluidAssembler::loop(int block, const KernelParams& kp, const State& s,
                          std::span<const int> subset, const core::CellTarget& target,
                          Post&& post) const {
  using E = NavierStokesElement<TU, TP>;
  constexpr int D = E::D;
  const BlockTab& tab = tabs_[block];
  const int nq = tab.u.num_points;
  std::vector<double> body(s.body ? static_cast<size_t>(nq) * D : 0);
  core::CellSource src(mesh_.blocks[block], dofs_, mesh_.coords.data());
  src.states = {s.x, s.hist, s.grid_velocity};
  src.subset = subset;
  typename E::Data data;
  data.body = s.body ? body.data() : nullptr;
  auto kernel = [&](const auto& cell, const BlockTab& t, double* R, double* K) {
    // Velocity then pressure DOFs (DofMap element order); the history's and the grid
    // velocity's velocity entries.
    data.X = cell.X;
    data.u = cell.values[0];
    data.p = cell.values[0] + E::NV;
    data.hist = s.hist ? cell.values[1] : nullptr;
    data.w = s.grid_velocity ? cell.values[2] : nullptr;
    if (s.body) {
      for (int q = 0; q < nq; ++q) {
        double xq[3] = {0, 0, 0};
        const double* Nq = t.u.values(q);
        for (int a = 0; a < E::NU; ++a)
          for (int i = 0; i < D; ++i) xq[i] += Nq[a] * cell.X[a * D + i];
        for (int i = 0; i < D; ++i) body[q * D + i] = (*s.body)[i](xq, s.time);
      }
    }
    E::evaluate(kp, t.u, t.p, data, R, K);
    post(cell, R, K);
  };
  core::cell_loop<TU, D, E::N>(src, core::uniform_rule(tab), kernel, target);
}

void FluidAssembler::assemble(const KernelParams& kp, const State& s, const core::MatrixBlock& K,
                              Eigen::Ref<Eigen::VectorXd> r) const {
  // Condensation needs the element matrix even for a residual alone.
  const bool condense = condensation_ && !condensation_->empty();
  core::CellTarget target(K, core::ScatterBy::equation, r.data(), core::ScatterBy::equation);
  target.element_matrix = condense;
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b) {
    dispatch(tech_, mesh_.blocks[b].type, [&]<CellType TU, CellType TP>() {
      constexpr int n = NavierStokesElement<TU, TP>::N;
      loop<TU, TP>(b, kp, s, {}, target, [&](const auto& cell, double* Re, double* Ke) {
        if (condense) condensation_->condense(b, cell.index, n, Ke, Re, static_cast<bool>(K));
      });
    });
  }
}

namespace {

std::vector<int> cells_of_block(const std::vector<std::pair<int, int>>& cells, int b) {
  std::vector<int> list;
  for (const auto& [cb, c] : cells)
    if (cb == b) list.push_back(c);
  return list;
}

}  // namespace

void FluidAssembler::cell_residuals(const KernelParams& kp, const State& s,
                                    const std::vector<std::pair<int, int>>& cells,
                                    Eigen::VectorXd& r_all) const {
  const auto target = core::CellTarget::vector_only(r_all.data(), core::ScatterBy::dof);
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b) {
    const std::vector<int> list = cells_of_block(cells, b);
    if (list.empty()) continue;
    dispatch(tech_, mesh_.blocks[b].type, [&]<CellType TU, CellType TP>() {
      loop<TU, TP>(b, kp, s, list, target, [](const auto&, double*, double*) {});
    });
  }
}

void FluidAssembler::cell_jacobians(const KernelParams& kp, const State& s,
                                    const std::vector<std::pair<int, int>>& cells,
                                    CellBlocks& out) const {
  // Nothing is scattered: the element matrices are recorded with their global DOFs.
  core::CellTarget target;
  target.element_matrix = true;
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b) {
    const std::vector<int> list = cells_of_block(cells, b);
    if (list.empty()) continue;
    dispatch(tech_, mesh_.blocks[b].type, [&]<CellType TU, CellType TP>() {
      constexpr int n = NavierStokesElement<TU, TP>::N;
      loop<TU, TP>(b, kp, s, list, target, [&](const auto& cell, double*, double* Ke) {
        const std::span<const int> gd(cell.dofs, n);
        std::copy(Ke, Ke + n * n, out.append(gd, gd));
      });
    });
  }
}

void FluidAssembler::cell_shape_derivatives(const KernelParams& kp, const State& s,
                                            double grid_factor, CellBlocks& out) const {
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b)
    dispatch(tech_, mesh_.blocks[b].type,
             [&]<CellType TU, CellType TP>() { shape_loop<TU, TP>(b, kp, s, grid_factor, out); });
}

template <CellType TU, CellType TP>
void FluidAssembler::shape_loop(int block, const KernelParams& kp, const State& s,
                                double grid_factor, CellBlocks& out) const {
  using E = NavierStokesElement<TU, TP>;
  constexpr int D = E::D;
  constexpr int C = E::NU * D;
  const BlockTab& tab = tabs_[block];
  const int nq = tab.u.num_points;
  std::vector<double> body(s.body ? static_cast<size_t>(nq) * D : 0);
  core::CellSource src(mesh_.blocks[block], dofs_, mesh_.coords.data());
  src.states = {s.x, s.hist, s.grid_velocity};
  // The kernel perturbs copies of the coordinates and the grid velocity (central differences of
  // the element residual); nothing is scattered, the blocks are recorded.
  auto kernel = [&](const auto& cell, const BlockTab& t, double*, double*) {
    double X[E::NU * D], w[E::NV], Rp[E::N], Rm[E::N];
    int cols[C];
    std::copy(cell.X, cell.X + C, X);
    if (s.grid_velocity) std::copy(cell.values[2], cell.values[2] + E::NV, w);
    typename E::Data data;
    data.X = X;
    data.u = cell.values[0];
    data.p = cell.values[0] + E::NV;
    data.hist = s.hist ? cell.values[1] : nullptr;
    data.w = s.grid_velocity ? w : nullptr;
    data.body = s.body ? body.data() : nullptr;
    auto residual = [&](double* R) {
      if (s.body) {
        for (int q = 0; q < nq; ++q) {
          double xq[3] = {0, 0, 0};
          const double* Nq = t.u.values(q);
          for (int a = 0; a < E::NU; ++a)
            for (int i = 0; i < D; ++i) xq[i] += Nq[a] * X[a * D + i];
          for (int i = 0; i < D; ++i) body[q * D + i] = (*s.body)[i](xq, s.time);
        }
      }
      std::fill(R, R + E::N, 0.0);
      E::evaluate(kp, t.u, t.p, data, R, nullptr);
    };
    for (int a = 0; a < E::NU; ++a)
      for (int i = 0; i < D; ++i) cols[a * D + i] = cell.nodes[a] * D + i;
    double size = 0;
    for (int a = 1; a < E::NU; ++a) {
      double d2 = 0;
      for (int i = 0; i < D; ++i) d2 += (X[a * D + i] - X[i]) * (X[a * D + i] - X[i]);
      size = std::max(size, d2);
    }
    const double eps = 1e-6 * std::sqrt(size);
    double* v = out.append(std::span<const int>(cell.dofs, E::N), std::span<const int>(cols, C));
    // Velocity DOF a * D + i of the element belongs to node a, component i (DofMap's
    // element order), like the coordinate X[a * D + i].
    for (int j = 0; j < C; ++j) {
      const double x0 = X[j], w0 = s.grid_velocity ? w[j] : 0.0;
      X[j] = x0 + eps;
      if (s.grid_velocity) w[j] = w0 + grid_factor * eps;
      residual(Rp);
      X[j] = x0 - eps;
      if (s.grid_velocity) w[j] = w0 - grid_factor * eps;
      residual(Rm);
      X[j] = x0;
      if (s.grid_velocity) w[j] = w0;
      for (int r = 0; r < E::N; ++r) v[r * C + j] = (Rp[r] - Rm[r]) / (2 * eps);
    }
  };
  core::cell_loop<TU, D, E::N>(src, core::uniform_rule(tab), kernel, core::CellTarget{});
}

double FluidAssembler::divergence_integral(const Eigen::VectorXd& x) const {
  double total = 0;
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b) {
    dispatch(tech_, mesh_.blocks[b].type, [&]<CellType TU, CellType TP>() {
      using E = NavierStokesElement<TU, TP>;
      constexpr int D = E::D;
      core::CellSource src(mesh_.blocks[b], dofs_, mesh_.coords.data());
      src.states[0] = &x;
      auto kernel = [&](const auto& cell, const BlockTab& t, double*, double*) {
        const core::Tabulation& tab = t.u;
        const double* u = cell.values[0];
        double dN[E::NU][D];
        for (int q = 0; q < tab.num_points; ++q) {
          core::PointGeometry<D> g;
          core::compute_jacobian<D>(E::NU, cell.X, tab.gradients(q), g);
          core::physical_gradients<D>(E::NU, tab.gradients(q), g, &dN[0][0]);
          double div = 0;
          for (int a = 0; a < E::NU; ++a)
            for (int i = 0; i < D; ++i) div += dN[a][i] * u[a * D + i];
          total += tab.weights[q] * g.detJ * div;
        }
      };
      core::cell_loop<TU, D, E::N>(src, core::uniform_rule(tabs_[b]), kernel, core::CellTarget{});
    });
  }
  return total;
}

void FluidAssembler::add_pressure_integrals(Eigen::VectorXd& w_all) const {
  const auto target = core::CellTarget::vector_only(w_all.data(), core::ScatterBy::dof);
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b) {
    dispatch(tech_, mesh_.blocks[b].type, [&]<CellType TU, CellType TP>() {
      using E = NavierStokesElement<TU, TP>;
      constexpr int D = E::D;
      const core::CellSource src(mesh_.blocks[b], dofs_, mesh_.coords.data());
      auto kernel = [&](const auto& cell, const BlockTab& t, double* w, double*) {
        for (int q = 0; q < t.u.num_points; ++q) {
          core::PointGeometry<D> g;
          core::compute_jacobian<D>(E::NU, cell.X, t.u.gradients(q), g);
          const double* P = t.p.values(q);
          for (int k = 0; k < E::NP; ++k) w[E::NV + k] += t.u.weights[q] * g.detJ * P[k];
        }
      };
      core::cell_loop<TU, D, E::N>(src, core::uniform_rule(tabs_[b]), kernel, target);
    });
  }
}

template <CellType TF, int D>
void FluidAssembler::traction_loop(const core::CellBlock& faces,
                                   const std::vector<core::Expression>& value, double t,
                                   const core::CellTarget& target) const {
  using F = TractionFace<TF, D>;
  const core::Tabulation& tab = face_tabs_.at(TF);
  const int nq = tab.num_points;
  std::vector<double> h(static_cast<size_t>(nq) * D);
  // The velocity DOFs of the face's nodes, node-major (a * D + i) as TractionFace orders them.
  core::CellSource src(faces, dofs_, mesh_.coords.data());
  src.field = 0;
  auto kernel = [&](const auto& cell, const core::Tabulation& rule, double* R, double*) {
    for (int q = 0; q < nq; ++q) {
      double xq[3] = {0, 0, 0};
      const double* Nq = rule.values(q);
      for (int a = 0; a < F::NF; ++a)
        for (int i = 0; i < D; ++i) xq[i] += Nq[a] * cell.X[a * D + i];
      for (int i = 0; i < D; ++i) h[q * D + i] = value[i](xq, t);
    }
    F::evaluate(rule, cell.X, h.data(), R);
  };
  core::cell_loop<TF, D, F::NF * D>(src, core::uniform_rule(tab), kernel, target);
}

void FluidAssembler::add_traction(const core::CellBlock& faces,
                                  const std::vector<core::Expression>& value, double t,
                                  double* r_eq, double* r_all) const {
  core::dispatch_cell(
      fluid_face_types, faces.type,
      [&]<CellType TF>() {
        constexpr int D = core::cell_dim(TF) + 1;
        if (r_eq)
          traction_loop<TF, D>(faces, value, t,
                               core::CellTarget::vector_only(r_eq, core::ScatterBy::equation));
        if (r_all)
          traction_loop<TF, D>(faces, value, t,
                               core::CellTarget::vector_only(r_all, core::ScatterBy::dof));
      },
      "fluid (faces)");
}

}  // namespace fsci::fluid

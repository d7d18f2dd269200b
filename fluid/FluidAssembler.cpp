#include "fluid/FluidAssembler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/fem/Assembler.hpp"
#include "core/fem/Quadrature.hpp"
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

// Calls f.template operator()<TU, TP>() for the (technology, cell type) pair.
template <class F>
void dispatch(ElementTechnology tech, CellType t, F&& f) {
  if (tech == ElementTechnology::taylor_hood) {
    switch (t) {
      case CellType::tri6:
        return f.template operator()<CellType::tri6, CellType::tri3>();
      case CellType::quad9:
        return f.template operator()<CellType::quad9, CellType::quad4>();
      case CellType::tet10:
        return f.template operator()<CellType::tet10, CellType::tet4>();
      case CellType::hex27:
        return f.template operator()<CellType::hex27, CellType::hex8>();
      default:
        break;
    }
  } else {
    switch (t) {
      case CellType::tri3:
        return f.template operator()<CellType::tri3, CellType::tri3>();
      case CellType::tri6:
        return f.template operator()<CellType::tri6, CellType::tri6>();
      case CellType::quad4:
        return f.template operator()<CellType::quad4, CellType::quad4>();
      case CellType::quad9:
        return f.template operator()<CellType::quad9, CellType::quad9>();
      case CellType::tet4:
        return f.template operator()<CellType::tet4, CellType::tet4>();
      case CellType::tet10:
        return f.template operator()<CellType::tet10, CellType::tet10>();
      case CellType::hex8:
        return f.template operator()<CellType::hex8, CellType::hex8>();
      case CellType::hex27:
        return f.template operator()<CellType::hex27, CellType::hex27>();
      default:
        break;
    }
  }
  throw std::invalid_argument("fluid: unsupported cell type " + std::string(core::cell_name(t)));
}

template <class F>
void dispatch_face(CellType t, F&& f) {
  switch (t) {
    case CellType::line2:
      return f.template operator()<CellType::line2, 2>();
    case CellType::line3:
      return f.template operator()<CellType::line3, 2>();
    case CellType::tri3:
      return f.template operator()<CellType::tri3, 3>();
    case CellType::tri6:
      return f.template operator()<CellType::tri6, 3>();
    case CellType::quad4:
      return f.template operator()<CellType::quad4, 3>();
    case CellType::quad9:
      return f.template operator()<CellType::quad9, 3>();
    default:
      break;
  }
  throw std::invalid_argument("fluid: unsupported face type " + std::string(core::cell_name(t)));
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

template <CellType TU, CellType TP, class Sink>
void FluidAssembler::loop(int block, const KernelParams& kp, const State& s,
                          const std::vector<int>* cells, bool with_matrix, Sink&& sink) const {
  using E = NavierStokesElement<TU, TP>;
  constexpr int D = E::D;
  const core::CellBlock& blk = mesh_.blocks[block];
  const BlockTab& tab = tabs_[block];
  const int nq = tab.u.num_points;
  std::vector<double> body(s.body ? static_cast<size_t>(nq) * D : 0);
  std::vector<double> R(E::N), K(with_matrix ? E::N * E::N : 0);
  int gd[E::N];
  double X[E::NU * D], u[E::NV], p[E::NP], h[E::NV], w[E::NV];
  typename E::Data data;
  data.X = X;
  data.u = u;
  data.p = p;
  data.hist = s.hist ? h : nullptr;
  data.w = s.grid_velocity ? w : nullptr;
  data.body = s.body ? body.data() : nullptr;
  const int ncells = cells ? static_cast<int>(cells->size()) : blk.num_cells();
  for (int ci = 0; ci < ncells; ++ci) {
    const int c = cells ? (*cells)[ci] : ci;
    auto nodes = blk.cell(c);
    dofs_.cell_dofs(nodes, TU, gd);
    for (int a = 0; a < E::NU; ++a)
      for (int i = 0; i < D; ++i) X[a * D + i] = mesh_.node(nodes[a])[i];
    for (int k = 0; k < E::NV; ++k) u[k] = (*s.x)[gd[k]];
    for (int k = 0; k < E::NP; ++k) p[k] = (*s.x)[gd[E::NV + k]];
    if (s.hist)
      for (int k = 0; k < E::NV; ++k) h[k] = (*s.hist)[gd[k]];
    if (s.grid_velocity)
      for (int k = 0; k < E::NV; ++k) w[k] = (*s.grid_velocity)[gd[k]];
    if (s.body) {
      for (int q = 0; q < nq; ++q) {
        double xq[3] = {0, 0, 0};
        const double* Nq = tab.u.values(q);
        for (int a = 0; a < E::NU; ++a)
          for (int i = 0; i < D; ++i) xq[i] += Nq[a] * X[a * D + i];
        for (int i = 0; i < D; ++i) body[q * D + i] = (*s.body)[i](xq, s.time);
      }
    }
    std::fill(R.begin(), R.end(), 0.0);
    if (with_matrix) std::fill(K.begin(), K.end(), 0.0);
    E::evaluate(kp, tab.u, tab.p, data, R.data(), with_matrix ? K.data() : nullptr);
    sink(c, std::span<const int>(gd, E::N), R.data(), with_matrix ? K.data() : nullptr);
  }
}

void FluidAssembler::assemble(const KernelParams& kp, const State& s, const core::MatrixBlock& K,
                              Eigen::Ref<Eigen::VectorXd> r) const {
  std::vector<int> eqs;
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b) {
    // Condensation needs the element matrix even for a residual alone.
    const bool condense = condensation_ && !condensation_->empty();
    dispatch(tech_, mesh_.blocks[b].type, [&]<CellType TU, CellType TP>() {
      eqs.resize(NavierStokesElement<TU, TP>::N);
      loop<TU, TP>(b, kp, s, nullptr, static_cast<bool>(K) || condense,
                   [&](int c, std::span<const int> gd, double* Re, double* Ke) {
                     const int n = static_cast<int>(gd.size());
                     if (condense) condensation_->condense(b, c, n, Ke, Re, static_cast<bool>(K));
                     for (int i = 0; i < n; ++i) eqs[i] = dofs_.equation(gd[i]);
                     if (K) K.add_square(eqs, Ke);
                     for (int i = 0; i < n; ++i)
                       if (eqs[i] >= 0) r[eqs[i]] += Re[i];
                   });
    });
  }
}

void FluidAssembler::cell_residuals(const KernelParams& kp, const State& s,
                                    const std::vector<std::pair<int, int>>& cells,
                                    Eigen::VectorXd& r_all) const {
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b) {
    std::vector<int> list;
    for (const auto& [cb, c] : cells)
      if (cb == b) list.push_back(c);
    if (list.empty()) continue;
    dispatch(tech_, mesh_.blocks[b].type, [&]<CellType TU, CellType TP>() {
      loop<TU, TP>(b, kp, s, &list, false,
                   [&](int, std::span<const int> gd, const double* Re, const double*) {
                     for (size_t i = 0; i < gd.size(); ++i) r_all[gd[i]] += Re[i];
                   });
    });
  }
}

void FluidAssembler::cell_jacobians(const KernelParams& kp, const State& s,
                                    const std::vector<std::pair<int, int>>& cells,
                                    CellBlocks& out) const {
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b) {
    std::vector<int> list;
    for (const auto& [cb, c] : cells)
      if (cb == b) list.push_back(c);
    if (list.empty()) continue;
    dispatch(tech_, mesh_.blocks[b].type, [&]<CellType TU, CellType TP>() {
      loop<TU, TP>(b, kp, s, &list, true,
                   [&](int, std::span<const int> gd, const double*, const double* Ke) {
                     double* v = out.append(gd, gd);
                     std::copy(Ke, Ke + gd.size() * gd.size(), v);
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
  const core::CellBlock& blk = mesh_.blocks[block];
  const BlockTab& tab = tabs_[block];
  const int nq = tab.u.num_points;
  std::vector<double> body(s.body ? static_cast<size_t>(nq) * D : 0);
  double Rp[E::N], Rm[E::N];
  int gd[E::N], cols[C];
  double X[E::NU * D], u[E::NV], p[E::NP], h[E::NV], w[E::NV];
  typename E::Data data;
  data.X = X;
  data.u = u;
  data.p = p;
  data.hist = s.hist ? h : nullptr;
  data.w = s.grid_velocity ? w : nullptr;
  data.body = s.body ? body.data() : nullptr;
  auto fill_body = [&] {
    if (!s.body) return;
    for (int q = 0; q < nq; ++q) {
      double xq[3] = {0, 0, 0};
      const double* Nq = tab.u.values(q);
      for (int a = 0; a < E::NU; ++a)
        for (int i = 0; i < D; ++i) xq[i] += Nq[a] * X[a * D + i];
      for (int i = 0; i < D; ++i) body[q * D + i] = (*s.body)[i](xq, s.time);
    }
  };
  auto residual = [&](double* R) {
    fill_body();
    std::fill(R, R + E::N, 0.0);
    E::evaluate(kp, tab.u, tab.p, data, R, nullptr);
  };
  for (int c = 0; c < blk.num_cells(); ++c) {
    auto nodes = blk.cell(c);
    dofs_.cell_dofs(nodes, TU, gd);
    for (int a = 0; a < E::NU; ++a)
      for (int i = 0; i < D; ++i) {
        X[a * D + i] = mesh_.node(nodes[a])[i];
        cols[a * D + i] = nodes[a] * D + i;
      }
    for (int k = 0; k < E::NV; ++k) u[k] = (*s.x)[gd[k]];
    for (int k = 0; k < E::NP; ++k) p[k] = (*s.x)[gd[E::NV + k]];
    if (s.hist)
      for (int k = 0; k < E::NV; ++k) h[k] = (*s.hist)[gd[k]];
    if (s.grid_velocity)
      for (int k = 0; k < E::NV; ++k) w[k] = (*s.grid_velocity)[gd[k]];
    double size = 0;
    for (int a = 1; a < E::NU; ++a) {
      double d2 = 0;
      for (int i = 0; i < D; ++i) d2 += (X[a * D + i] - X[i]) * (X[a * D + i] - X[i]);
      size = std::max(size, d2);
    }
    const double eps = 1e-6 * std::sqrt(size);
    double* v = out.append(std::span<const int>(gd, E::N), std::span<const int>(cols, C));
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
  }
}

double FluidAssembler::divergence_integral(const Eigen::VectorXd& x) const {
  double total = 0;
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b) {
    dispatch(tech_, mesh_.blocks[b].type, [&]<CellType TU, CellType TP>() {
      using E = NavierStokesElement<TU, TP>;
      constexpr int D = E::D;
      const core::CellBlock& blk = mesh_.blocks[b];
      const core::Tabulation& tab = tabs_[b].u;
      int gd[E::N];
      double X[E::NU * D], dN[E::NU][D];
      for (int c = 0; c < blk.num_cells(); ++c) {
        auto nodes = blk.cell(c);
        dofs_.cell_dofs(nodes, TU, gd);
        for (int a = 0; a < E::NU; ++a)
          for (int i = 0; i < D; ++i) X[a * D + i] = mesh_.node(nodes[a])[i];
        for (int q = 0; q < tab.num_points; ++q) {
          core::PointGeometry<D> g;
          core::compute_jacobian<D>(E::NU, X, tab.gradients(q), g);
          core::physical_gradients<D>(E::NU, tab.gradients(q), g, &dN[0][0]);
          double div = 0;
          for (int a = 0; a < E::NU; ++a)
            for (int i = 0; i < D; ++i) div += dN[a][i] * x[gd[a * D + i]];
          total += tab.weights[q] * g.detJ * div;
        }
      }
    });
  }
  return total;
}

void FluidAssembler::add_pressure_integrals(Eigen::VectorXd& w_all) const {
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b) {
    dispatch(tech_, mesh_.blocks[b].type, [&]<CellType TU, CellType TP>() {
      using E = NavierStokesElement<TU, TP>;
      constexpr int D = E::D;
      const core::CellBlock& blk = mesh_.blocks[b];
      const BlockTab& tab = tabs_[b];
      int gd[E::N];
      double X[E::NU * D];
      for (int c = 0; c < blk.num_cells(); ++c) {
        auto nodes = blk.cell(c);
        dofs_.cell_dofs(nodes, TU, gd);
        for (int a = 0; a < E::NU; ++a)
          for (int i = 0; i < D; ++i) X[a * D + i] = mesh_.node(nodes[a])[i];
        for (int q = 0; q < tab.u.num_points; ++q) {
          core::PointGeometry<D> g;
          core::compute_jacobian<D>(E::NU, X, tab.u.gradients(q), g);
          const double* P = tab.p.values(q);
          for (int k = 0; k < E::NP; ++k) w_all[gd[E::NV + k]] += tab.u.weights[q] * g.detJ * P[k];
        }
      }
    });
  }
}

template <CellType TF, int D>
void FluidAssembler::traction_loop(const core::CellBlock& faces,
                                   const std::vector<core::Expression>& value, double t,
                                   double* r_eq, double* r_all) const {
  using F = TractionFace<TF, D>;
  const core::Tabulation& tab = face_tabs_.at(TF);
  const int nq = tab.num_points;
  std::vector<double> h(static_cast<size_t>(nq) * D);
  double X[F::NF * D], R[F::NF * D];
  for (int f = 0; f < faces.num_cells(); ++f) {
    auto nodes = faces.cell(f);
    for (int a = 0; a < F::NF; ++a)
      for (int i = 0; i < D; ++i) X[a * D + i] = mesh_.node(nodes[a])[i];
    for (int q = 0; q < nq; ++q) {
      double xq[3] = {0, 0, 0};
      const double* Nq = tab.values(q);
      for (int a = 0; a < F::NF; ++a)
        for (int i = 0; i < D; ++i) xq[i] += Nq[a] * X[a * D + i];
      for (int i = 0; i < D; ++i) h[q * D + i] = value[i](xq, t);
    }
    std::fill(R, R + F::NF * D, 0.0);
    F::evaluate(tab, X, h.data(), R);
    for (int a = 0; a < F::NF; ++a)
      for (int i = 0; i < D; ++i) {
        const int g = dofs_.dof(0, nodes[a], i);
        if (r_all) r_all[g] += R[a * D + i];
        const int e = dofs_.equation(g);
        if (r_eq && e >= 0) r_eq[e] += R[a * D + i];
      }
  }
}

void FluidAssembler::add_traction(const core::CellBlock& faces,
                                  const std::vector<core::Expression>& value, double t,
                                  double* r_eq, double* r_all) const {
  dispatch_face(faces.type,
                [&]<CellType TF, int D>() { traction_loop<TF, D>(faces, value, t, r_eq, r_all); });
}

}  // namespace fsci::fluid

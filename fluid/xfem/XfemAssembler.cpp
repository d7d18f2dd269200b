#include "fluid/xfem/XfemAssembler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/fem/Geometry.hpp"
#include "core/fem/Quadrature.hpp"
#include "fluid/FluidAssembler.hpp"
#include "fluid/NavierStokesElement.hpp"
#include "fluid/cut/CutQuadrature.hpp"
#include "fluid/xfem/GhostPenalty.hpp"
#include "fluid/xfem/NitscheInterface.hpp"

namespace fsci::fluid::xfem {

using core::CellType;

namespace {

// Calls f.template operator()<TU, TP>() for the cell types the XFEM fluid supports.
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
  throw std::invalid_argument("xfem: unsupported cell type " + std::string(core::cell_name(t)));
}

}  // namespace

XfemAssembler::XfemAssembler(const core::Mesh& mesh, const core::DofMap& dofs,
                             ElementTechnology tech, int quadrature_degree,
                             const EmbeddedParams& params)
    : mesh_(mesh), dofs_(dofs), tech_(tech), params_(params), multiplier_(mesh, dofs, tech) {
  int order = 1;
  for (const auto& b : mesh.blocks) order = std::max(order, core::cell_order(b.type));
  degree_ = quadrature_degree > 0 ? quadrature_degree : 2 * order + 1;
  int total = 0;
  for (const auto& b : mesh.blocks) {
    block_start_.push_back(total);
    total += b.num_cells();
    const auto& rule = core::quadrature(b.type, degree_);
    tab_u_.push_back(core::tabulate(b.type, rule, true));
    tab_p_.push_back(core::tabulate(pressure_cell_type(tech, b.type), rule, false));
  }
  faces_ = interior_faces(mesh);
  cell_faces_ = faces_of_cells(faces_, total);
}

void XfemAssembler::pattern(core::SparseMatrix& K) const {
  core::SparsityBuilder builder(dofs_.num_equations());
  std::vector<int> g, e, g1;
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b) {
    const auto& blk = mesh_.blocks[b];
    const int n = dofs_.cell_num_dofs(blk.type);
    g.resize(n);
    e.resize(n);
    for (int c = 0; c < blk.num_cells(); ++c) {
      if (!cut_.cut->has_fluid(block_start_[b] + c)) continue;
      dofs_.cell_dofs(blk.cell(c), blk.type, g.data());
      for (int i = 0; i < n; ++i) e[i] = g[i] < 0 ? -1 : dofs_.equation(g[i]);
      builder.add(e);
    }
  }
  if (cut_.ghost_faces)
    for (int f : *cut_.ghost_faces) {
      e.clear();
      for (int s = 0; s < 2; ++s) {
        const auto [b, c] = cut_.cut->block_cell(faces_[f].cell[s]);
        const auto& blk = mesh_.blocks[b];
        g.resize(dofs_.cell_num_dofs(blk.type));
        dofs_.cell_dofs(blk.cell(c), blk.type, g.data());
        for (int d : g) e.push_back(d < 0 ? -1 : dofs_.equation(d));
      }
      builder.add(e);
    }
  if (cut_.patches) multiplier_.extend_pattern(*cut_.patches, *cut_.rules, builder);
  builder.build(K);
}

template <CellType TU, CellType TP>
void XfemAssembler::volume_loop(int block, const KernelParams& kp, const State& s,
                                core::SparseMatrix* K, Eigen::VectorXd* r) const {
  using E = NavierStokesElement<TU, TP>;
  constexpr int D = E::D;
  const core::CellBlock& blk = mesh_.blocks[block];
  double R[E::N], Ke[E::N * E::N];
  int gd[E::N], eq[E::N];
  double X[E::NU * D], u[E::NV], p[E::NP], h[E::NV];
  std::vector<double> body;
  typename E::Data data;
  data.X = X;
  data.u = u;
  data.p = p;
  data.hist = s.hist ? h : nullptr;
  for (int c = 0; c < blk.num_cells(); ++c) {
    const int cid = block_start_[block] + c;
    if (!cut_.cut->has_fluid(cid)) continue;
    const CutCellRule* rule = cut_.rules->find(cid);
    const core::Tabulation& tu = rule ? rule->u : tab_u_[block];
    const core::Tabulation& tp = rule ? rule->p : tab_p_[block];
    auto nodes = blk.cell(c);
    dofs_.cell_dofs(nodes, TU, gd);
    for (int a = 0; a < E::NU; ++a)
      for (int i = 0; i < D; ++i) X[a * D + i] = mesh_.node(nodes[a])[i];
    for (int k = 0; k < E::NV; ++k) u[k] = (*s.x)[gd[k]];
    for (int k = 0; k < E::NP; ++k) p[k] = (*s.x)[gd[E::NV + k]];
    if (s.hist)
      for (int k = 0; k < E::NV; ++k) h[k] = (*s.hist)[gd[k]];
    if (s.body) {
      body.resize(static_cast<size_t>(tu.num_points) * D);
      for (int q = 0; q < tu.num_points; ++q) {
        double xq[3] = {0, 0, 0};
        const double* Nq = tu.values(q);
        for (int a = 0; a < E::NU; ++a)
          for (int i = 0; i < D; ++i) xq[i] += Nq[a] * X[a * D + i];
        for (int i = 0; i < D; ++i) body[q * D + i] = (*s.body)[i](xq, s.time);
      }
      data.body = body.data();
    }
    std::fill(R, R + E::N, 0.0);
    if (K) std::fill(Ke, Ke + E::N * E::N, 0.0);
    E::evaluate(kp, tu, tp, data, R, K ? Ke : nullptr);
    for (int i = 0; i < E::N; ++i) eq[i] = dofs_.equation(gd[i]);
    if (K) K->add_square<E::N>(eq, Ke);
    if (r)
      for (int i = 0; i < E::N; ++i)
        if (eq[i] >= 0) (*r)[eq[i]] += R[i];
  }
}

template <CellType TU, CellType TP>
void XfemAssembler::nitsche_loop(int block, const KernelParams& kp, const State& s,
                                 core::SparseMatrix* K, Eigen::VectorXd* r,
                                 std::vector<std::vector<double>>* tractions) const {
  using NI = NitscheInterface<TU, TP>;
  constexpr int D = NI::D;
  const core::CellBlock& blk = mesh_.blocks[block];
  double R[NI::N], Ke[NI::N * NI::N];
  int gd[NI::N], eq[NI::N];
  double X[NI::NU * D], u[NI::NV], p[NI::NP];
  const auto rules = cut_.rules->rules();
  for (size_t ri = 0; ri < rules.size(); ++ri) {
    const CutCellRule& rule = rules[ri];
    if (rule.boundary.size() == 0) continue;
    const auto [b, c] = cut_.cut->block_cell(rule.cell);
    if (b != block) continue;
    auto nodes = blk.cell(c);
    dofs_.cell_dofs(nodes, TU, gd);
    for (int a = 0; a < NI::NU; ++a)
      for (int i = 0; i < D; ++i) X[a * D + i] = mesh_.node(nodes[a])[i];
    for (int k = 0; k < NI::NV; ++k) u[k] = (*s.x)[gd[k]];
    for (int k = 0; k < NI::NP; ++k) p[k] = (*s.x)[gd[NI::NV + k]];
    const double* g = (*cut_.g)[ri].data();
    if (tractions) {
      auto& t = (*tractions)[ri];
      t.assign(3 * static_cast<size_t>(rule.boundary.size()), 0.0);
      double dN[NI::NU][D], P[NI::NP];
      for (int q = 0; q < rule.boundary.size(); ++q) {
        const auto pt = NI::point(kp, params_.nitsche_penalty, rule.h, rule.ub, rule.pb, X, u, p,
                                  &rule.boundary.normal[3 * q], g + 3 * q, 1.0, q, dN, P);
        for (int i = 0; i < D; ++i) t[3 * q + i] = -(pt.t[i] - pt.alpha * (pt.uq[i] - pt.g[i]));
      }
      continue;
    }
    std::fill(R, R + NI::N, 0.0);
    if (K) std::fill(Ke, Ke + NI::N * NI::N, 0.0);
    NI::evaluate(kp, params_.nitsche_penalty, rule.h, rule.ub, rule.pb,
                 rule.boundary.weights.data(), rule.boundary.normal.data(), X, u, p, g, R,
                 K ? Ke : nullptr);
    for (int i = 0; i < NI::N; ++i) eq[i] = dofs_.equation(gd[i]);
    if (K) K->add_square<NI::N>(eq, Ke);
    if (r)
      for (int i = 0; i < NI::N; ++i)
        if (eq[i] >= 0) (*r)[eq[i]] += R[i];
  }
}

const XfemAssembler::FacePoints& XfemAssembler::face_points(int f) {
  auto it = face_points_.find(f);
  if (it != face_points_.end()) return it->second;
  FacePoints fp;
  const InteriorFace& face = faces_[f];
  const auto [b0, c0] = cut_.cut->block_cell(face.cell[0]);
  const auto [b1, c1] = cut_.cut->block_cell(face.cell[1]);
  const auto& blk0 = mesh_.blocks[b0];
  const auto& blk1 = mesh_.blocks[b1];
  const int D = mesh_.dim;
  const CellType ft = core::cell_face_type(blk0.type, face.local_face[0]);
  const auto fn = core::cell_face_nodes(blk0.type, face.local_face[0]);
  const int nf = core::cell_num_nodes(ft);
  const auto ref = core::cell_reference_nodes(blk0.type);
  const auto& rule = core::quadrature(ft, degree_);
  const auto Xv1 = cell_vertices(mesh_, b1, c1);
  std::vector<double> Nf(nf), dNf(static_cast<size_t>(nf) * (D - 1)),
      Xf(static_cast<size_t>(nf) * D);
  for (int a = 0; a < nf; ++a)
    for (int i = 0; i < D; ++i) Xf[a * D + i] = mesh_.node(blk0.cell(c0)[fn[a]])[i];
  for (int q = 0; q < rule.size(); ++q) {
    core::shape_values(ft, rule.point(q), Nf.data());
    core::shape_gradients(ft, rule.point(q), dNf.data());
    double xi0[3] = {0, 0, 0}, x[3] = {0, 0, 0}, xi1[3] = {0, 0, 0};
    for (int a = 0; a < nf; ++a)
      for (int i = 0; i < D; ++i) {
        xi0[i] += Nf[a] * ref[3 * fn[a] + i];
        x[i] += Nf[a] * Xf[a * D + i];
      }
    if (!cut::reference_coordinates(blk1.type, Xv1.data(), x, xi1))
      throw std::runtime_error("xfem: a face point could not be mapped to its neighbour cell");
    double ds;
    if (D == 2) {
      Eigen::Vector2d n;
      ds = rule.weights[q] * core::surface_measure_and_normal<2>(nf, Xf.data(), dNf.data(), n);
    } else {
      Eigen::Vector3d n;
      ds = rule.weights[q] * core::surface_measure_and_normal<3>(nf, Xf.data(), dNf.data(), n);
    }
    fp.xi0.insert(fp.xi0.end(), xi0, xi0 + D);
    fp.xi1.insert(fp.xi1.end(), xi1, xi1 + D);
    fp.ds.push_back(ds);
  }
  fp.nq = rule.size();
  double vol = 0;
  {
    const auto Xv0 = cell_vertices(mesh_, b0, c0);
    double xi[3] = {0, 0, 0};
    const bool simplex = core::is_simplex(blk0.type);
    for (int i = 0; i < D; ++i) xi[i] = simplex ? 1.0 / (D + 1) : 0.0;
    vol = cut::vertex_jacobian_det(blk0.type, Xv0.data(), xi) *
          core::cell_reference_volume(core::linear_cell_type(blk0.type));
  }
  fp.h = std::pow(std::fabs(vol), 1.0 / D);
  return face_points_.emplace(f, std::move(fp)).first->second;
}

template <CellType TU, CellType TP>
void XfemAssembler::ghost_loop(const KernelParams& kp, const State& s, core::SparseMatrix* K,
                               Eigen::VectorXd* r) {
  using G = GhostPenaltyFace<TU, TP>;
  constexpr int D = G::D;
  constexpr int M = 2 * G::N;
  double R[M];
  std::vector<double> Ke(K ? M * M : 0);
  int gd[M], eq[M];
  double X0[G::NU * D], X1[G::NU * D], v0[G::N], v1[G::N];
  for (int f : *cut_.ghost_faces) {
    const InteriorFace& face = faces_[f];
    double* X[2] = {X0, X1};
    double* v[2] = {v0, v1};
    bool ok = true;
    for (int side = 0; side < 2; ++side) {
      const auto [b, c] = cut_.cut->block_cell(face.cell[side]);
      if (mesh_.blocks[b].type != TU) ok = false;
      if (!ok) break;
      auto nodes = mesh_.blocks[b].cell(c);
      dofs_.cell_dofs(nodes, TU, gd + side * G::N);
      for (int a = 0; a < G::NU; ++a)
        for (int i = 0; i < D; ++i) X[side][a * D + i] = mesh_.node(nodes[a])[i];
      for (int k = 0; k < G::N; ++k) v[side][k] = (*s.x)[gd[side * G::N + k]];
    }
    if (!ok) continue;
    const FacePoints& fp = face_points(f);
    std::fill(R, R + M, 0.0);
    if (K) std::fill(Ke.begin(), Ke.end(), 0.0);
    G::evaluate(kp, params_.ghost, fp.h, fp.nq, fp.xi0.data(), fp.xi1.data(), fp.ds.data(), X0, X1,
                v0, v1, R, K ? Ke.data() : nullptr);
    for (int i = 0; i < M; ++i) eq[i] = dofs_.equation(gd[i]);
    if (K) K->add(std::span<const int>(eq, M), Ke.data());
    if (r)
      for (int i = 0; i < M; ++i)
        if (eq[i] >= 0) (*r)[eq[i]] += R[i];
  }
}

void XfemAssembler::assemble(const KernelParams& kp, const State& s, core::SparseMatrix* K,
                             Eigen::VectorXd* r) {
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b)
    dispatch(tech_, mesh_.blocks[b].type, [&]<CellType TU, CellType TP>() {
      volume_loop<TU, TP>(b, kp, s, K, r);
      if (params_.method == EmbeddedMethod::nitsche) nitsche_loop<TU, TP>(b, kp, s, K, r, nullptr);
    });
  if (params_.method == EmbeddedMethod::lagrange_multiplier && cut_.patches)
    multiplier_.evaluate(kp, *cut_.patches, *cut_.rules, *cut_.g, tab_u_, tab_p_,
                         params_.fictitious_weight, *s.x, K, r);
  if (params_.ghost.enabled && cut_.ghost_faces && !cut_.ghost_faces->empty())
    dispatch(tech_, mesh_.blocks[0].type,
             [&]<CellType TU, CellType TP>() { ghost_loop<TU, TP>(kp, s, K, r); });
}

void XfemAssembler::interface_tractions(const KernelParams& kp, const State& s,
                                        std::vector<std::vector<double>>& t) {
  const auto rules = cut_.rules->rules();
  t.assign(rules.size(), {});
  if (params_.method == EmbeddedMethod::lagrange_multiplier) {
    if (cut_.patches)
      multiplier_.evaluate(kp, *cut_.patches, *cut_.rules, *cut_.g, tab_u_, tab_p_,
                           params_.fictitious_weight, *s.x, nullptr, nullptr);
    for (size_t ri = 0; ri < rules.size(); ++ri)
      multiplier_.traction(*cut_.rules, static_cast<int>(ri), t[ri]);
    return;
  }
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b)
    dispatch(tech_, mesh_.blocks[b].type, [&]<CellType TU, CellType TP>() {
      nitsche_loop<TU, TP>(b, kp, s, nullptr, nullptr, &t);
    });
}

double XfemAssembler::divergence_integral(const Eigen::VectorXd& x) const {
  double total = 0;
  const int D = mesh_.dim;
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b) {
    const auto& blk = mesh_.blocks[b];
    const int nu = blk.nodes_per_cell();
    std::vector<int> gd(dofs_.cell_num_dofs(blk.type));
    std::vector<double> X(static_cast<size_t>(nu) * D), dN(static_cast<size_t>(nu) * D);
    for (int c = 0; c < blk.num_cells(); ++c) {
      const int cid = block_start_[b] + c;
      if (!cut_.cut->has_fluid(cid)) continue;
      const CutCellRule* rule = cut_.rules->find(cid);
      const core::Tabulation& tu = rule ? rule->u : tab_u_[b];
      auto nodes = blk.cell(c);
      dofs_.cell_dofs(nodes, blk.type, gd.data());
      for (int a = 0; a < nu; ++a)
        for (int i = 0; i < D; ++i) X[a * D + i] = mesh_.node(nodes[a])[i];
      for (int q = 0; q < tu.num_points; ++q) {
        double div = 0, detJ;
        if (D == 2) {
          core::PointGeometry<2> g;
          core::compute_jacobian<2>(nu, X.data(), tu.gradients(q), g);
          core::physical_gradients<2>(nu, tu.gradients(q), g, dN.data());
          detJ = g.detJ;
        } else {
          core::PointGeometry<3> g;
          core::compute_jacobian<3>(nu, X.data(), tu.gradients(q), g);
          core::physical_gradients<3>(nu, tu.gradients(q), g, dN.data());
          detJ = g.detJ;
        }
        for (int a = 0; a < nu; ++a)
          for (int i = 0; i < D; ++i) div += dN[a * D + i] * x[gd[a * D + i]];
        total += tu.weights[q] * detJ * div;
      }
    }
  }
  return total;
}

}  // namespace fsci::fluid::xfem

#include "fluid/xfem/XfemAssembler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/fem/CellLoop.hpp"
#include "core/fem/Geometry.hpp"
#include "core/fem/Quadrature.hpp"
#include "fluid/FluidAssembler.hpp"
#include "fluid/FluidCellTypes.hpp"
#include "fluid/NavierStokesElement.hpp"
#include "fluid/cut/CutQuadrature.hpp"
#include "fluid/xfem/GhostPenalty.hpp"
#include "fluid/xfem/NitscheInterface.hpp"

namespace fsci::fluid::xfem {

using core::CellType;

namespace {

template <class F>
void dispatch(ElementTechnology tech, CellType t, F&& f) {
  dispatch_fluid_cell(tech, t, f, "xfem");
}

core::CellTarget target_of(core::SparseMatrix* K, Eigen::VectorXd* r) {
  return core::CellTarget(core::MatrixBlock::of(K), core::ScatterBy::equation,
                          r ? r->data() : nullptr, core::ScatterBy::equation);
}

// The quadrature of one cell for the Navier-Stokes kernel: the cut cell's rule or the whole cell's.
struct VolumeRule {
  const core::Tabulation& u;
  const core::Tabulation& p;
};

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

void XfemAssembler::set_cut(const CutData& d) {
  cut_ = d;
  multiplier_.invalidate();
  fluid_cells_.assign(mesh_.blocks.size(), {});
  boundary_cells_.assign(mesh_.blocks.size(), {});
  if (!cut_.cut) return;
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b)
    for (int c = 0; c < mesh_.blocks[b].num_cells(); ++c)
      if (cut_.cut->has_fluid(block_start_[b] + c)) fluid_cells_[b].push_back(c);
  if (!cut_.rules) return;
  for (const CutCellRule& rule : cut_.rules->rules())  // sorted by cell: local order per block
    if (rule.boundary.size() > 0) {
      const auto [b, c] = cut_.cut->block_cell(rule.cell);
      boundary_cells_[b].push_back(c);
    }
}

void XfemAssembler::pattern(core::SparseMatrix& K) const {
  core::SparsityBuilder builder(dofs_.num_equations());
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b)
    if (!fluid_cells_[b].empty())  // (an empty subset would mean every cell)
      core::add_cell_couplings(builder, mesh_.blocks[b], dofs_, core::ScatterBy::equation,
                               fluid_cells_[b]);
  std::vector<int> g, e;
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
  core::CellSource src(mesh_.blocks[block], dofs_, mesh_.coords.data());
  src.states = {s.x, s.hist, nullptr};
  src.subset = fluid_cells_[block];  // fictitious cells are not visited
  if (src.subset.empty()) return;    // (an empty subset would mean every cell)
  auto rules = [&](int c) {
    const CutCellRule* rule = cut_.rules->find(block_start_[block] + c);
    return rule ? VolumeRule{rule->u, rule->p} : VolumeRule{tab_u_[block], tab_p_[block]};
  };
  std::vector<double> body;
  typename E::Data data;
  auto kernel = [&](const auto& cell, const VolumeRule& rule, double* R, double* Ke) {
    data.X = cell.X;
    data.u = cell.values[0];
    data.p = cell.values[0] + E::NV;
    data.hist = s.hist ? cell.values[1] : nullptr;
    if (s.body) {
      body.resize(static_cast<size_t>(rule.u.num_points) * D);
      for (int q = 0; q < rule.u.num_points; ++q) {
        double xq[3] = {0, 0, 0};
        const double* Nq = rule.u.values(q);
        for (int a = 0; a < E::NU; ++a)
          for (int i = 0; i < D; ++i) xq[i] += Nq[a] * cell.X[a * D + i];
        for (int i = 0; i < D; ++i) body[q * D + i] = (*s.body)[i](xq, s.time);
      }
      data.body = body.data();
    }
    E::evaluate(kp, rule.u, rule.p, data, R, Ke);
  };
  core::cell_loop<TU, D, E::N>(src, rules, kernel, target_of(K, r));
}

template <CellType TU, CellType TP>
void XfemAssembler::nitsche_loop(int block, const KernelParams& kp, const State& s,
                                 core::SparseMatrix* K, Eigen::VectorXd* r,
                                 std::vector<std::vector<double>>* tractions) const {
  using NI = NitscheInterface<TU, TP>;
  constexpr int D = NI::D;
  core::CellSource src(mesh_.blocks[block], dofs_, mesh_.coords.data());
  src.states[0] = s.x;
  src.subset = boundary_cells_[block];  // the cells the interface passes through
  if (src.subset.empty()) return;
  const CutCellRule* first = cut_.rules->rules().data();
  auto rules = [&](int c) -> const CutCellRule& {
    return *cut_.rules->find(block_start_[block] + c);
  };
  auto kernel = [&](const auto& cell, const CutCellRule& rule, double* R, double* Ke) {
    const size_t ri = static_cast<size_t>(&rule - first);
    const double* X = cell.X;
    const double* u = cell.values[0];
    const double* p = cell.values[0] + NI::NV;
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
      return;
    }
    NI::evaluate(kp, params_.nitsche_penalty, rule.h, rule.ub, rule.pb,
                 rule.boundary.weights.data(), rule.boundary.normal.data(), X, u, p, g, R, Ke);
  };
  core::cell_loop<TU, D, NI::N>(src, rules, kernel,
                                tractions ? core::CellTarget{} : target_of(K, r));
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
  for (int b = 0; b < static_cast<int>(mesh_.blocks.size()); ++b)
    dispatch(tech_, mesh_.blocks[b].type, [&]<CellType TU, CellType TP>() {
      using E = NavierStokesElement<TU, TP>;
      constexpr int D = E::D;
      core::CellSource src(mesh_.blocks[b], dofs_, mesh_.coords.data());
      src.states[0] = &x;
      src.subset = fluid_cells_[b];
      if (src.subset.empty()) return;
      auto rules = [&](int c) -> const core::Tabulation& {
        const CutCellRule* rule = cut_.rules->find(block_start_[b] + c);
        return rule ? rule->u : tab_u_[b];
      };
      auto kernel = [&](const auto& cell, const core::Tabulation& tu, double*, double*) {
        const double* u = cell.values[0];
        double dN[E::NU][D];
        for (int q = 0; q < tu.num_points; ++q) {
          core::PointGeometry<D> g;
          core::compute_jacobian<D>(E::NU, cell.X, tu.gradients(q), g);
          core::physical_gradients<D>(E::NU, tu.gradients(q), g, &dN[0][0]);
          double div = 0;
          for (int a = 0; a < E::NU; ++a)
            for (int i = 0; i < D; ++i) div += dN[a][i] * u[a * D + i];
          total += tu.weights[q] * g.detJ * div;
        }
      };
      core::cell_loop<TU, D, E::N>(src, rules, kernel, core::CellTarget{});
    });
  return total;
}

}  // namespace fsci::fluid::xfem

// MortarContact: setup, geometry and search, the tangent pattern, and the per-iteration pipeline
// (values, active set, linearization, condensation, recovery). Monitor, output and checkpoint
// in ContactOutput.cpp.
#include "contact/MortarContact.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <stdexcept>

#include "core/log/Log.hpp"

namespace fsci::contact {

namespace {

// CPU time of this thread: the parts' shares stay meaningful on a loaded machine.
double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Adds the CPU time from construction to destruction to `into`.
struct CpuTimer {
  double& into;
  double t0 = cpu_seconds();
  explicit CpuTimer(double& target) : into(target) {}
  ~CpuTimer() { into += cpu_seconds() - t0; }
  CpuTimer(const CpuTimer&) = delete;
  CpuTimer& operator=(const CpuTimer&) = delete;
};

}  // namespace

MortarContact::MortarContact(ContactParams params) : params_(std::move(params)) {
  if (params_.pairs.empty()) throw std::invalid_argument("MortarContact: no contact pairs");
  if (!(params_.pattern_margin >= params_.search_margin))
    throw std::invalid_argument("MortarContact: pattern_margin must be >= search_margin");
}

MortarContact::~MortarContact() = default;

void MortarContact::setup(const core::NewtonContext& ctx) {
  if (ready_) return;
  dim_ = ctx.dim;
  pairs_.clear();
  pairs_.resize(params_.pairs.size());
  std::vector<int> role(ctx.mesh.num_nodes(), 0);  // 1 slave, 2 master
  for (size_t p = 0; p < pairs_.size(); ++p) {
    ContactPair& cp = pairs_[p];
    cp.params = params_.pairs[p];
    cp.setup(ctx.mesh, ctx.dofs);
    // One role per node over all pairs: the condensation replaces slave rows and adds them into
    // master rows, which must not be slave rows of another pair.
    for (int n : cp.slave.field_node) {
      if (role[n] != 0)
        throw std::invalid_argument("contact " + cp.params.name + ": node " + std::to_string(n) +
                                    " of slave '" + cp.params.slave +
                                    "' is already a slave or master node of another pair");
      role[n] = 1;
    }
  }
  for (auto& cp : pairs_)
    if (!cp.plane && !cp.master.rigid())
      for (int n : cp.master.field_node) {
        if (role[n] == 1)
          throw std::invalid_argument("contact " + cp.params.name + ": master '" +
                                      cp.params.master + "' node " + std::to_string(n) +
                                      " is a slave node of a pair");
        role[n] = 2;
      }
  build_neighbours(ctx.mesh);
  f_committed_.setZero(ctx.dofs.num_dofs());
  for (const auto& cp : pairs_)
    core::logger("contact")->info(
        "{}: slave '{}' ({} {} faces, {} nodes) against {}, c_n = {:.4g}", cp.params.name,
        cp.params.slave, cp.slave.num_faces(), core::cell_name(cp.slave.type), cp.slave.num_nodes(),
        cp.plane ? std::string("a rigid plane")
                 : "'" + cp.master.name + "' (" + std::to_string(cp.master.num_faces()) + " " +
                       std::string(core::cell_name(cp.master.type)) + " faces" +
                       (cp.master.rigid() ? ", rigid)" : ")"),
        cp.params.c_n);
  ready_ = true;
}

void MortarContact::build_neighbours(const core::Mesh& mesh) {
  neighbours_.assign(pairs_.size(), {});
  for (size_t p = 0; p < pairs_.size(); ++p) {
    const ContactSurface& s = pairs_[p].slave;
    std::vector<int> local(mesh.num_nodes(), -1);
    for (int j = 0; j < s.num_nodes(); ++j) local[s.field_node[j]] = j;
    auto& nb = neighbours_[p];
    nb.assign(s.num_nodes(), {});
    for (const auto& blk : mesh.blocks)
      for (int c = 0; c < blk.num_cells(); ++c) {
        const auto cell = blk.cell(c);
        for (int n : cell)
          if (local[n] >= 0) nb[local[n]].insert(nb[local[n]].end(), cell.begin(), cell.end());
      }
    for (auto& v : nb) {
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
    }
  }
}

void MortarContact::update_geometry(const core::NewtonContext& ctx) {
  if (geometry_valid_ && geometry_t_ == ctx.time && geometry_x_.size() == ctx.x.size() &&
      geometry_x_ == ctx.x)
    return;
  for (auto& cp : pairs_) {
    {
      const CpuTimer timer(timings_.geometry);
      cp.update(ctx.x, ctx.time);
    }
    const CpuTimer timer(timings_.search);
    cp.search(params_.search_margin, cp.cand_offsets, cp.cand_master);
  }
  geometry_x_ = ctx.x;
  geometry_t_ = ctx.time;
  geometry_valid_ = true;
}

void MortarContact::extend_pattern(core::SparsityBuilder& pattern, const core::NewtonContext& ctx) {
  setup(ctx);
  update_geometry(ctx);
  ++pattern_rebuilds_;
  const core::DofMap& dofs = ctx.dofs;
  auto eqs_of = [&](int node, std::vector<int>& out) {
    for (int c = 0; c < dim_; ++c) {
      const int d = dofs.dof(0, node, c);
      out.push_back(d < 0 ? -1 : dofs.equation(d));
    }
  };
  std::vector<int> rows, cols, offs, cand;
  for (size_t p = 0; p < pairs_.size(); ++p) {
    ContactPair& cp = pairs_[p];
    cp.search(params_.pattern_margin, offs, cand);
    cp.pattern_pairs.clear();
    for (int s = 0; s < cp.slave.num_faces(); ++s)
      for (int k = offs[s]; k < offs[s + 1]; ++k)
        cp.pattern_pairs.push_back(ContactPair::key(s, cand[k]));
    std::sort(cp.pattern_pairs.begin(), cp.pattern_pairs.end());
    const ContactSurface& sl = cp.slave;
    const bool deformable_master = !cp.plane && !cp.master.rigid();
    // Columns of slave node j's rows: its structural neighbours, the patches of its faces (the
    // normals) and the master nodes its faces may couple to.
    std::vector<std::vector<int>> R = neighbours_[p];
    std::vector<std::vector<int>> face_masters(sl.num_faces());
    for (int s = 0; s < sl.num_faces(); ++s) {
      std::vector<int>& fm = face_masters[s];
      if (deformable_master)
        for (int k = offs[s]; k < offs[s + 1]; ++k)
          for (int l : cp.master.face(cand[k])) fm.push_back(cp.master.field_node[l]);
      std::sort(fm.begin(), fm.end());
      fm.erase(std::unique(fm.begin(), fm.end()), fm.end());
      for (int a : sl.face(s)) {
        auto& r = R[a];
        for (int b : sl.face(s))
          for (int q : cp.normals.patch_of(b)) r.push_back(sl.field_node[q]);
        r.insert(r.end(), fm.begin(), fm.end());
      }
    }
    for (auto& r : R) {
      std::sort(r.begin(), r.end());
      r.erase(std::unique(r.begin(), r.end()), r.end());
    }
    std::vector<std::vector<int>> Rcols(sl.num_nodes());
    for (int j = 0; j < sl.num_nodes(); ++j) {
      for (int n : R[j]) eqs_of(n, Rcols[j]);
      rows.clear();
      eqs_of(sl.field_node[j], rows);
      pattern.add(rows, Rcols[j]);
    }
    if (!deformable_master) continue;
    for (int s = 0; s < sl.num_faces(); ++s)
      for (int ln : face_masters[s]) {
        rows.clear();
        eqs_of(ln, rows);
        for (int a : sl.face(s)) pattern.add(rows, Rcols[a]);
      }
  }
}

bool MortarContact::needs_new_pattern(const core::NewtonContext& ctx) {
  setup(ctx);
  update_geometry(ctx);
  for (const auto& cp : pairs_)
    if (!cp.candidates_in_pattern()) {
      core::logger("contact")->debug("a search candidate is outside the reserved pattern: rebuild");
      return true;
    }
  return false;
}

void MortarContact::begin_step(const core::NewtonContext& ctx) {
  setup(ctx);
  geometry_valid_ = false;
}

void MortarContact::evaluate(const core::NewtonContext& ctx, Eigen::VectorXd& r,
                             core::SparseMatrix* J) {
  setup(ctx);
  if (ctx.iteration < 0) return;  // a predictor: the bodies alone (see the header)
  update_geometry(ctx);
  const core::DofMap& dofs = ctx.dofs;
  const double w = ctx.weight_new;
  // The active set moves with the Newton iterations (evaluations with a tangent); residual-only
  // evaluations (line-search trials) keep it.
  if (J) changed_ = false;
  ++timings_.evaluations;
  if (J) ++timings_.tangent_evaluations;
  int entered = 0, left = 0;
  for (auto& cp : pairs_) {
    if (J && !cp.candidates_in_pattern())
      throw std::logic_error(
          "MortarContact::evaluate: the tangent pattern lacks contact couplings "
          "(needs_new_pattern() was not honoured)");
    const CpuTimer timer(timings_.integrate);
    cp.integrate_values(params_.mortar, ctx.time);
    if (J) changed_ = cp.update_active_set(params_.min_coverage, &entered, &left) || changed_;
  }
  if (J)
    core::logger("contact")->debug(
        "iteration {}: {} active nodes (+{} -{}), max penetration {:.3e}, max pressure {:.4g}",
        ctx.iteration, active_nodes(), entered, left, max_penetration(), max_contact_pressure());
  double condense_t0 = cpu_seconds();
  if (ctx.weight_old != 0.0 && f_committed_.size() == r.size()) r += ctx.weight_old * f_committed_;

  std::vector<CondensedNode>& nodes = J ? nodes_ : trial_nodes_;
  nodes.clear();
  std::vector<char> select;
  for (size_t p = 0; p < pairs_.size(); ++p) {
    ContactPair& cp = pairs_[p];
    const ContactSurface& sl = cp.slave;
    // Linearize where a multiplier acts (contact stiffness) or a constraint row is needed.
    select.assign(sl.num_faces(), 0);
    for (int f = 0; f < sl.num_faces(); ++f)
      for (int a : sl.face(f)) select[f] = select[f] || cp.z[a] != 0.0 || cp.active[a];
    LinearizationInput lin;
    lin.dofs = &dofs;
    lin.z = &cp.z;
    lin.force_normal = &cp.force_normal;
    lin.force_normal_dn = cp.plane ? nullptr : &cp.normals.dn;
    lin.weight = w;
    if (J) {
      const double t0 = cpu_seconds();
      cp.integrator->linearize(cp.input(params_.mortar), lin, select, J, cp.data);
      const double t1 = cpu_seconds();
      timings_.linearize += t1 - t0;
      condense_t0 += t1 - t0;  // not condensation time
    }

    // Contact forces with the current multipliers at the constrained DOFs (support reactions).
    for (int j = 0; j < sl.num_nodes(); ++j) {
      const double zj = cp.z[j];
      if (zj == 0.0) continue;
      const Eigen::Vector3d& n = cp.force_normal[j];
      for (int c = 0; c < dim_; ++c) {
        const int d = sl.dofs[j][c];
        if (d >= 0 && dofs.equation(d) < 0) r[d] += w * zj * cp.data.D[j] * n[c];
      }
      if (cp.plane) continue;
      for (const auto& [l, m] : cp.data.M[j])
        for (int c = 0; c < dim_; ++c) {
          const int d = cp.master.dofs[l][c];
          if (d >= 0 && dofs.equation(d) < 0) r[d] -= w * zj * m * n[c];
        }
    }
    // The active nodes' condensation data.
    for (int j = 0; j < sl.num_nodes(); ++j) {
      if (!cp.active[j]) continue;
      CondensedNode nd;
      int eqs[3] = {-1, -1, -1};
      for (int c = 0; c < dim_; ++c) eqs[c] = sl.dofs[j][c] < 0 ? -1 : dofs.equation(sl.dofs[j][c]);
      if (!nd.set_free_basis(sl.dofs[j].data(), eqs, cp.force_normal[j], dim_)) {
        cp.active[j] = 0;  // the normal lies in constrained directions: no contact force
        cp.z[j] = 0.0;
        continue;
      }
      nd.pair = static_cast<int>(p);
      nd.node = j;
      const double Dj = cp.data.D[j];
      nd.wD = w * Dj;
      nd.G = cp.data.G[j];
      for (const auto& [dof, v] : cp.data.dG[j]) {
        const int e = dofs.equation(dof);
        if (e >= 0) nd.gap_row.emplace_back(e, v);
      }
      if (!cp.plane)
        for (const auto& [l, m] : cp.data.M[j])
          for (int c = 0; c < dim_; ++c) {
            const int d = cp.master.dofs[l][c];
            if (d < 0) continue;
            nd.master_dofs.emplace_back(d, dofs.equation(d));
            nd.master_coef.push_back(m / Dj * cp.force_normal[j][c]);
          }
      nodes.push_back(std::move(nd));
    }
  }
  if (J && cond_.pattern_id() != J->pattern_id()) {
    std::vector<char> slave_eq(dofs.num_equations(), 0);
    for (const auto& cp : pairs_)
      for (const auto& d : cp.slave.dofs)
        for (int c = 0; c < dim_; ++c)
          if (d[c] >= 0 && dofs.equation(d[c]) >= 0) slave_eq[dofs.equation(d[c])] = 1;
    cond_.prepare(*J, slave_eq);
  }
  cond_.apply(nodes, r, J);
  if (J) sdx_.assign(nodes_.size(), 0.0);
  timings_.condense += cpu_seconds() - condense_t0;
}

void MortarContact::recover(const core::NewtonContext& ctx, const Eigen::VectorXd& dx) {
  geometry_valid_ = false;
  if (ctx.iteration < 0) return;  // a predictor's increment: no multiplier moves
  const CpuTimer timer(timings_.condense);
  const core::DofMap& dofs = ctx.dofs;
  if (numbering_version_ != dofs.numbering_version() ||
      static_cast<int>(eq_to_dof_.size()) != dofs.num_equations()) {
    eq_to_dof_.assign(dofs.num_equations(), -1);
    for (int d = 0; d < dofs.num_dofs(); ++d)
      if (dofs.equation(d) >= 0) eq_to_dof_[dofs.equation(d)] = d;
    numbering_version_ = dofs.numbering_version();
  }
  double dz2 = 0;
  for (auto& cp : pairs_) {
    for (int j = 0; j < cp.slave.num_nodes(); ++j) {
      if (!cp.active[j] && cp.z[j] != 0.0) dz2 += cp.z[j] * cp.z[j];
      if (!cp.active[j]) cp.z[j] = 0.0;
    }
  }
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const CondensedNode& nd = nodes_[i];
    ContactPair& cp = pairs_[nd.pair];
    sdx_[i] += Condensation::s_dot(nd, dx, eq_to_dof_);
    const double z = -(nd.rho + sdx_[i]) / nd.wD;
    dz2 += (z - cp.z[nd.node]) * (z - cp.z[nd.node]);
    cp.z[nd.node] = z;
  }
  dz_norm_ = std::sqrt(dz2);
}

int MortarContact::num_unknowns() const {
  // One multiplier per slave node (before the set-up: at least one per pair).
  if (!ready_) return static_cast<int>(params_.pairs.size());
  int n = 0;
  for (const auto& cp : pairs_) n += cp.slave.num_nodes();
  return n;
}

double MortarContact::unknowns_norm() const {
  double s = 0;
  for (const auto& cp : pairs_)
    for (double z : cp.z) s += z * z;
  return std::sqrt(s);
}

void MortarContact::commit(const core::NewtonContext& ctx) {
  contact_force_vector(f_committed_, ctx.dofs.num_dofs());
  for (auto& cp : pairs_) {
    cp.z_committed = cp.z;
    cp.active_committed = cp.active;
    cp.commit_positions(ctx.x, ctx.time);
  }
  geometry_valid_ = false;
}

void MortarContact::reject() {
  for (auto& cp : pairs_) {
    cp.z = cp.z_committed;
    cp.active = cp.active_committed;
  }
  geometry_valid_ = false;
}

void MortarContact::contact_force_vector(Eigen::VectorXd& f, int num_dofs) const {
  f.setZero(num_dofs);
  for (const auto& cp : pairs_)
    for (int j = 0; j < cp.slave.num_nodes(); ++j) {
      const double zj = cp.z[j];
      if (zj == 0.0) continue;
      const Eigen::Vector3d& n = cp.force_normal[j];
      for (int c = 0; c < dim_; ++c)
        if (cp.slave.dofs[j][c] >= 0) f[cp.slave.dofs[j][c]] += zj * cp.data.D[j] * n[c];
      if (cp.plane) continue;
      for (const auto& [l, m] : cp.data.M[j])
        for (int c = 0; c < dim_; ++c)
          if (cp.master.dofs[l][c] >= 0) f[cp.master.dofs[l][c]] -= zj * m * n[c];
    }
}

}  // namespace fsci::contact

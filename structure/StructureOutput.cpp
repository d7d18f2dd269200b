// StructureField output side: monitor columns, XDMF/HDF5 fields (displacement, velocity,
// acceleration, Cauchy and von Mises stress per cell and recovered at nodes), checkpoints.
#include <cmath>
#include <stdexcept>

#include "core/io/Checkpoint.hpp"
#include "core/io/XdmfWriter.hpp"
#include "core/log/Log.hpp"
#include "structure/StructureFieldImpl.hpp"

namespace fsci::structure {

namespace {

bool is_global(MonitorQuantity q) {
  return q == MonitorQuantity::kinetic_energy || q == MonitorQuantity::strain_energy ||
         q == MonitorQuantity::total_energy || q == MonitorQuantity::newton_iterations;
}

std::vector<std::string> builtin_columns(bool dynamic) {
  if (dynamic) return {"kinetic_energy", "strain_energy"};
  return {};
}

}  // namespace

std::vector<std::string> StructureField::monitor_columns() const {
  std::vector<std::string> cols;
  for (const auto& m : cfg_.monitors) cols.push_back(m.name);
  for (const auto& b : builtin_columns(cfg_.dynamic))
    if (std::find(cols.begin(), cols.end(), b) == cols.end()) cols.push_back(b);
  for (auto& c : contributions_.monitor_columns()) cols.push_back(std::move(c));
  return cols;
}

void StructureField::monitor(std::map<std::string, double>& row) const {
  for (const auto& m : cfg_.monitors) row[m.name] = monitor_value(m);
  for (const auto& b : builtin_columns(cfg_.dynamic)) {
    if (row.count(b)) continue;
    row[b] = b == "kinetic_energy" ? kinetic_energy() : strain_energy();
  }
  contributions_.monitor(row);
}

double StructureField::monitor_value(const MonitorConfig& m) const {
  switch (m.quantity) {
    case MonitorQuantity::kinetic_energy:
      return kinetic_energy();
    case MonitorQuantity::strain_energy:
      return strain_energy();
    case MonitorQuantity::total_energy:
      return kinetic_energy() + strain_energy();
    case MonitorQuantity::newton_iterations:
      return newton_result_.iterations;
    default:
      break;
  }
  const int comp = m.component;
  // Nodal value of the monitored quantity at node n.
  auto nodal_value = [&](int n) {
    const int dof = dofs_.dof(0, n, comp);
    switch (m.quantity) {
      case MonitorQuantity::displacement:
        return dof >= 0 ? d_[dof] : 0.0;
      case MonitorQuantity::velocity:
        return dof >= 0 ? v_[dof] : 0.0;
      case MonitorQuantity::acceleration:
        return dof >= 0 ? a_[dof] : 0.0;
      case MonitorQuantity::position:
        return mesh_.node(n)[comp] + (dof >= 0 ? d_[dof] : 0.0);
      case MonitorQuantity::reaction:
        return dof >= 0 ? R_[dof] : 0.0;
      default:
        return 0.0;
    }
  };
  if (m.boundary) {
    const std::vector<int> nodes = boundary_nodes(*m.boundary);
    double s = 0;
    for (int n : nodes) s += nodal_value(n);
    if (m.quantity == MonitorQuantity::reaction || nodes.empty()) return s;
    return s / static_cast<double>(nodes.size());
  }
  if (m.point && !is_global(m.quantity)) {
    if (!locator_) locator_.emplace(mesh_);
    const auto where = locator_->locate(*m.point);
    if (!where) return std::nan("");
    std::vector<double> values(mesh_.num_nodes());
    // Only the nodes of the located cell matter, but the locator takes a full nodal array.
    const core::CellBlock& cells = mesh_.blocks[where->block];
    for (int n : cells.cell(where->cell)) values[n] = nodal_value(n);
    double out = 0;
    locator_->evaluate(*where, values, 1, &out);
    return out;
  }
  return std::nan("");
}

void StructureField::open_output(const std::string& dir, bool resume, double resume_time) {
  writer_ = std::make_unique<core::XdmfWriter>(
      dir, "structure", mesh_, resume ? std::optional<double>(resume_time) : std::nullopt);
}

void StructureField::write_output(double t) {
  if (!writer_) throw std::logic_error("StructureField::write_output: open_output first");
  const auto& o = cfg_.output;
  std::vector<core::OutputField> point, cell;
  auto nodal_field = [&](const char* name, const Eigen::VectorXd& v) {
    core::OutputField f{name, dim_, {}};
    const Eigen::MatrixXd nv = nodal(v);
    f.data.resize(static_cast<size_t>(mesh_.num_nodes()) * dim_);
    for (int n = 0; n < mesh_.num_nodes(); ++n)
      for (int i = 0; i < dim_; ++i) f.data[static_cast<size_t>(n) * dim_ + i] = nv(n, i);
    point.push_back(std::move(f));
  };
  if (o.displacement) nodal_field("displacement", d_);
  if (o.velocity) nodal_field("velocity", v_);
  if (o.acceleration) nodal_field("acceleration", a_);
  if (o.stress || o.von_mises) {
    std::vector<double> sigma, vm;
    cell_stress(sigma, vm);
    const bool want_cell = o.recovery != StressRecovery::nodal;
    const bool want_nodal = o.recovery != StressRecovery::cell;
    if (want_cell && o.stress) cell.push_back({"stress", 9, sigma});
    if (want_cell && o.von_mises) cell.push_back({"von_mises", 1, vm});
    if (want_nodal) {
      // Recovery: average of the adjacent cells' mean values, weighted by cell volume.
      const int nn = mesh_.num_nodes();
      std::vector<double> ns(static_cast<size_t>(nn) * 9, 0.0), nvm(nn, 0.0), w(nn, 0.0);
      size_t k = 0;
      for (const Block& b : blocks_) {
        const core::CellBlock& cells = mesh_.blocks[b.mesh_block];
        const int npc = cells.nodes_per_cell();
        std::vector<double> Xc(static_cast<size_t>(npc) * dim_);
        for (int c = 0; c < cells.num_cells(); ++c, ++k) {
          gather_coordinates(mesh_, cells.cell(c), dim_, Xc.data());
          const double* X = Xc.data();
          double vol = 0;
          for (int q = 0; q < b.mass_tab.num_points; ++q) {
            // 3 x 3 with a unit (2,2) entry in 2D, so det is the in-plane Jacobian.
            Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
            J.topLeftCorner(dim_, dim_).setZero();
            const double* dN = b.mass_tab.gradients(q);
            for (int a = 0; a < npc; ++a)
              for (int i = 0; i < dim_; ++i)
                for (int j = 0; j < dim_; ++j) J(i, j) += X[a * dim_ + i] * dN[a * dim_ + j];
            vol += b.mass_tab.weights[q] * J.determinant();
          }
          for (int n : cells.cell(c)) {
            for (int i = 0; i < 9; ++i)
              ns[static_cast<size_t>(n) * 9 + i] += vol * sigma[k * 9 + i];
            nvm[n] += vol * vm[k];
            w[n] += vol;
          }
        }
      }
      for (int n = 0; n < nn; ++n) {
        if (w[n] == 0) continue;
        for (int i = 0; i < 9; ++i) ns[static_cast<size_t>(n) * 9 + i] /= w[n];
        nvm[n] /= w[n];
      }
      if (o.stress) point.push_back({"stress_nodal", 9, std::move(ns)});
      if (o.von_mises) point.push_back({"von_mises_nodal", 1, std::move(nvm)});
    }
  }
  contributions_.output_fields(newton_context(), point);
  writer_->write_step(t, point, cell);
}

void StructureField::save(core::Checkpoint& cp) const {
  cp.vectors["structure/displacement"] = dn_;
  cp.vectors["structure/velocity"] = vn_;
  cp.vectors["structure/acceleration"] = an_;
  cp.vectors["structure/state_force"] = fstate_n_;
  cp.vectors["structure/external_force"] = fext_n_;
  cp.vectors["structure/interface_force"] = fcoup_n_;
  cp.scalars["structure/time"] = t_;
  if (factor_current_ && d_factored_.size() == dn_.size())
    cp.vectors["structure/factored_displacement"] = d_factored_;
  cp.strings["structure/linear_solver"] = newton_->linear_solver().name();
  contributions_.save(cp, "structure/");
}

void StructureField::restore_factorization(const Eigen::VectorXd& d_factored) {
  const Eigen::VectorXd fstate = fstate_, R = R_;
  d_ = d_factored;
  Eigen::VectorXd r;
  evaluate(r, &K_);
  try {
    newton_->linear_solver().factorize(K_);
    newton_->adopt_factorization(K_);
    d_factored_ = d_factored;
    factor_current_ = inverted_message_.empty();
  } catch (const core::LinearSolverError&) {
    factor_current_ = false;  // the run goes on without the predictor's first use
  }
  inverted_message_.clear();
  d_ = dn_;
  fstate_ = fstate;
  R_ = R;
}

void StructureField::load(const core::Checkpoint& cp) {
  auto get = [&](const char* name, Eigen::VectorXd& v) {
    const Eigen::VectorXd& s = cp.vector(std::string("structure/") + name);
    if (s.size() != dofs_.num_dofs())
      throw std::runtime_error(std::string("structure checkpoint: '") + name + "' has " +
                               std::to_string(s.size()) + " values, the field has " +
                               std::to_string(dofs_.num_dofs()) + " DOFs");
    v = s;
  };
  get("displacement", dn_);
  get("velocity", vn_);
  get("acceleration", an_);
  get("state_force", fstate_n_);
  get("external_force", fext_n_);
  get("interface_force", fcoup_n_);
  auto it = cp.scalars.find("structure/time");
  t_ = t_new_ = it != cp.scalars.end() ? it->second : cp.time;
  d_ = dn_;
  v_ = vn_;
  a_ = an_;
  fstate_ = fstate_n_;
  fext_ = fext_n_;
  fcoup_ = fcoup_n_;
  factor_current_ = false;  // the solver's factorization belongs to the state before the load
  step_prepared_ = false;
  contributions_.load(cp, "structure/");
  update_interface_surface();
  // The run switched from CHOLMOD to UMFPACK (an indefinite tangent): so does the restart.
  auto ls = cp.strings.find("structure/linear_solver");
  if (ls != cp.strings.end() && ls->second == "umfpack" && !cfg_.linear_solver_given &&
      std::string(newton_->linear_solver().name()) == "cholmod") {
    core::LinearSolverParams lp = cfg_.linear;
    lp.kind = core::LinearSolverKind::umfpack;
    newton_ = std::make_unique<core::NewtonSolver>(cfg_.newton, core::make_linear_solver(lp),
                                                   "structure.newton");
    K_.set_symmetric(false);
  }
  // The load predictor of the next step reuses the factorization the run ended with.
  auto fd = cp.vectors.find("structure/factored_displacement");
  if (fd != cp.vectors.end() && fd->second.size() == dofs_.num_dofs() && !cfg_.dynamic &&
      contributions_.empty() && cfg_.interface.empty())
    restore_factorization(fd->second);
}

}  // namespace fsci::structure

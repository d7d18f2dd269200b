// XfemFluidField: commit, monitors, interface forces, output and checkpoints.
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/io/XdmfWriter.hpp"
#include "core/log/Log.hpp"
#include "core/mesh/PointLocator.hpp"
#include "fluid/cut/CutOutput.hpp"
#include "fluid/xfem/XfemAssembler.hpp"
#include "fluid/xfem/XfemFluidField.hpp"

namespace fsci::fluid::xfem {

void XfemFluidField::interface_forces(std::vector<std::array<double, 3>>& totals,
                                      Eigen::Matrix3Xd* nodal) {
  XfemAssembler::State s;
  s.x = &x_;
  s.hist = has_hist_ ? &hist_ : nullptr;
  s.time = t_new_;
  std::vector<std::vector<double>> t;
  assembler_->interface_tractions(kp_, s, t);
  totals.assign(bodies_.size(), {0, 0, 0});
  if (nodal)
    *nodal = Eigen::Matrix3Xd::Zero(3, coupled_ >= 0 ? bodies_[coupled_].surface.num_nodes() : 0);
  const auto rs = rules_.rules();
  double N[9];
  for (size_t i = 0; i < rs.size(); ++i) {
    const auto& br = rs[i].boundary;
    for (int q = 0; q < br.size(); ++q) {
      const int b = br.surface[q];
      for (int k = 0; k < 3; ++k) totals[b][k] += br.weights[q] * t[i][3 * q + k];
      if (nodal && b == coupled_) {
        // Consistent nodal forces on the coupled surface's nodes (eq. 50): the traction times
        // the face's shape function of the node, over the boundary cells.
        const auto& surf = bodies_[b].surface;
        const int nn = core::cell_num_nodes(surf.face_type);
        core::shape_values(surf.face_type, &br.eta[2 * q], N);
        for (int a = 0; a < nn; ++a) {
          const int node = surf.faces[static_cast<size_t>(br.face[q]) * nn + a];
          for (int k = 0; k < 3; ++k) (*nodal)(k, node) += br.weights[q] * N[a] * t[i][3 * q + k];
        }
      }
    }
  }
}

Eigen::Matrix3Xd XfemFluidField::coupled_nodal_forces() {
  if (coupled_ < 0) return Eigen::Matrix3Xd(3, 0);
  std::vector<std::array<double, 3>> tot;
  Eigen::Matrix3Xd nodal;
  interface_forces(tot, &nodal);
  return closure_->fold_forces(nodal);  // the closure's forces go to the free ends
}

std::vector<std::vector<double>> XfemFluidField::interface_tractions() {
  XfemAssembler::State s;
  s.x = &x_;
  s.hist = has_hist_ ? &hist_ : nullptr;
  s.time = t_new_;
  std::vector<std::vector<double>> t;
  assembler_->interface_tractions(kp_, s, t);
  return t;
}

std::array<double, 3> XfemFluidField::body_force(int b) {
  std::vector<std::array<double, 3>> tot;
  interface_forces(tot, nullptr);
  return tot[b];
}

void XfemFluidField::commit_step() {
  if (has_hist_) {
    udot_n_ = kp_.alpha0 * x_ - hist_;
    for (int n = 0; n < cfg_.fluid.mesh.num_nodes(); ++n) {
      const int d = dofs_.dof(1, n, 0);
      if (d >= 0) udot_n_[d] = 0;
    }
  } else {
    udot_n_.setZero();
  }
  x_nm1_ = x_n_;
  x_n_ = x_;
  dt_prev_ = dt_;
  t_n_ = t_new_;
  active_n_ = active_;
  ++steps_done_;
  compute_monitors();
  core::logger("fluid")->debug(
      "xfem step t = {}: {} Newton iterations, |Omega+| = {:.10g}, int div u = {:.3e}, {} nodes "
      "with fluid ({} new)",
      t_new_, last_iterations_, fluid_volume_, mass_defect_, num_active_nodes(), newly_active_);
}

void XfemFluidField::reject_step() {
  x_ = x_n_;
  t_new_ = t_n_;
}

void XfemFluidField::compute_monitors() {
  interface_forces(forces_, nullptr);
  fluid_volume_ = cut_->fluid_volume();
  mass_defect_ = assembler_->divergence_integral(x_);
  if (!cfg_.fluid.points.empty()) {
    const auto p = nodal_pressure();
    const auto u = nodal_velocity();
    for (size_t k = 0; k < cfg_.fluid.points.size(); ++k) {
      const auto& pm = cfg_.fluid.points[k];
      auto loc = locator_->locate(pm.position);
      double v = std::numeric_limits<double>::quiet_NaN();
      if (loc) {
        const int cid = cut_->cell_id(loc->block, loc->cell);
        if (cut_->has_fluid(cid)) {
          if (pm.quantity == PointQuantity::pressure) {
            locator_->evaluate(*loc, p, 1, &v);
          } else {
            double uv[3] = {0, 0, 0};
            locator_->evaluate(*loc, u, cfg_.fluid.dim, uv);
            v = uv[static_cast<int>(pm.quantity) - 1];
          }
        }
      }
      point_values_[k] = v;
    }
  }
}

std::vector<std::string> XfemFluidField::monitor_columns() const {
  std::vector<std::string> cols;
  const int dim = cfg_.fluid.dim;
  for (const auto& b : cfg_.bodies) {
    if (!b.monitor_force) continue;
    for (const char* c : {"drag", "lift"}) cols.push_back(b.prefix + c);
    if (dim == 3) cols.push_back(b.prefix + "side");
    for (const char* c : {"c_d", "c_l"}) cols.push_back(b.prefix + c);
    if (dim == 3) cols.push_back(b.prefix + "c_s");
  }
  if (cfg_.coupled_force.enabled) {
    const std::string& p = cfg_.coupled_force.prefix;
    for (const char* c : {"drag", "lift"}) cols.push_back(p + c);
    if (dim == 3) cols.push_back(p + "side");
    for (const char* c : {"c_d", "c_l"}) cols.push_back(p + c);
    if (dim == 3) cols.push_back(p + "c_s");
  }
  for (const auto& p : cfg_.fluid.points) cols.push_back(p.name);
  for (const char* c : {"fluid_volume", "mass_defect", "active_nodes", "fluid_iterations"})
    cols.push_back(c);
  return cols;
}

void XfemFluidField::monitor(std::map<std::string, double>& row) const {
  for (size_t i = 0; i < cfg_.bodies.size(); ++i) {
    const auto& b = cfg_.bodies[i];
    if (!b.monitor_force) continue;
    const auto& F = forces_[i];
    const double q = 0.5 * cfg_.fluid.density * b.reference_velocity * b.reference_velocity *
                     b.reference_length * b.depth;
    row[b.prefix + "drag"] = F[0];
    row[b.prefix + "lift"] = F[1];
    row[b.prefix + "c_d"] = F[0] / q;
    row[b.prefix + "c_l"] = F[1] / q;
    if (cfg_.fluid.dim == 3) {
      row[b.prefix + "side"] = F[2];
      row[b.prefix + "c_s"] = F[2] / q;
    }
  }
  if (const auto& m = cfg_.coupled_force; m.enabled && coupled_ >= 0) {
    // The coupled surface's force plus the listed bodies' (e.g. flag + cylinder).
    std::array<double, 3> F = forces_[coupled_];
    for (int b : m.with_bodies)
      for (int i = 0; i < 3; ++i) F[i] += forces_[b][i];
    const double q = 0.5 * cfg_.fluid.density * m.reference_velocity * m.reference_velocity *
                     m.reference_length * m.depth;
    row[m.prefix + "drag"] = F[0];
    row[m.prefix + "lift"] = F[1];
    row[m.prefix + "c_d"] = F[0] / q;
    row[m.prefix + "c_l"] = F[1] / q;
    if (cfg_.fluid.dim == 3) {
      row[m.prefix + "side"] = F[2];
      row[m.prefix + "c_s"] = F[2] / q;
    }
  }
  for (size_t k = 0; k < cfg_.fluid.points.size(); ++k)
    row[cfg_.fluid.points[k].name] = point_values_[k];
  row["fluid_volume"] = fluid_volume_;
  row["mass_defect"] = mass_defect_;
  row["active_nodes"] = num_active_nodes();
  row["fluid_iterations"] = last_iterations_;
}

std::vector<double> XfemFluidField::nodal_velocity() const {
  const int dim = cfg_.fluid.dim;
  std::vector<double> u(static_cast<size_t>(cfg_.fluid.mesh.num_nodes()) * dim, 0.0);
  for (int n = 0; n < cfg_.fluid.mesh.num_nodes(); ++n)
    if (active_[n])
      for (int i = 0; i < dim; ++i) u[n * dim + i] = x_[dofs_.dof(0, n, i)];
  return u;
}

std::vector<double> XfemFluidField::nodal_pressure() const {
  // Taylor-Hood: the pressure lives on the vertices; other nodes are written as zero.
  std::vector<double> p(cfg_.fluid.mesh.num_nodes(), 0.0);
  for (int n = 0; n < cfg_.fluid.mesh.num_nodes(); ++n) {
    const int d = dofs_.dof(1, n, 0);
    if (active_[n] && d >= 0) p[n] = x_[d];
  }
  return p;
}

void XfemFluidField::open_output(const std::string& dir, bool resume, double resume_time) {
  output_dir_ = dir;
  writer_ = std::make_unique<core::XdmfWriter>(
      dir, "fluid", cfg_.fluid.mesh,
      resume ? std::optional<double>(resume_time) : std::optional<double>());
}

void XfemFluidField::write_output(double t) {
  if (!writer_) return;
  std::vector<core::OutputField> point, cell;
  const int dim = cfg_.fluid.dim;
  for (const auto& f : cfg_.fluid.output_fields) {
    if (f == "velocity") point.push_back({"velocity", dim, nodal_velocity()});
    if (f == "pressure") point.push_back({"pressure", 1, nodal_pressure()});
  }
  std::vector<double> act(active_.begin(), active_.end());
  point.push_back({"active", 1, act});
  cut::cut_fields(*cut_, point, cell);
  writer_->write_step(t, point, cell);
  if (cfg_.write_cut_cells) cut::write_cut_cells(*cut_, output_dir_, "fluid_cut", t);
}

void XfemFluidField::save(core::Checkpoint& cp) const {
  cp.vectors["fluid/x_n"] = x_n_;
  cp.vectors["fluid/x_nm1"] = x_nm1_;
  cp.vectors["fluid/udot_n"] = udot_n_;
  cp.scalars["fluid/t_n"] = t_n_;
  cp.scalars["fluid/dt_prev"] = dt_prev_;
  cp.scalars["fluid/steps_done"] = steps_done_;
  if (coupled_ >= 0) {
    // Where the coupled surface was at t_n: the DOF set of t_n is re-cut from it on load.
    const Eigen::Matrix3Xd& x = coupled_surface_.current;
    const Eigen::Matrix3Xd& v = bodies_[coupled_].velocity;
    cp.vectors["fluid/interface_positions"] = Eigen::Map<const Eigen::VectorXd>(x.data(), x.size());
    cp.vectors["fluid/interface_velocities"] =
        Eigen::Map<const Eigen::VectorXd>(v.data(), 3 * coupled_surface_.num_nodes());
  }
}

void XfemFluidField::load(const core::Checkpoint& cp) {
  const auto& xn = cp.vector("fluid/x_n");
  if (xn.size() != dofs_.num_dofs())
    throw std::runtime_error("fluid: checkpoint has " + std::to_string(xn.size()) +
                             " DOFs, the field has " + std::to_string(dofs_.num_dofs()) +
                             " (different mesh or element?)");
  x_n_ = xn;
  x_nm1_ = cp.vector("fluid/x_nm1");
  udot_n_ = cp.vector("fluid/udot_n");
  t_n_ = t_new_ = cp.scalars.at("fluid/t_n");
  dt_prev_ = cp.scalars.at("fluid/dt_prev");
  steps_done_ = static_cast<int>(cp.scalars.at("fluid/steps_done"));
  x_ = x_n_;
  // The DOF set of t_n, from a re-cut there: DOF numbers do not depend on the cut, so the
  // checkpoint holds every node's values and the active set is recomputed, not stored.
  if (coupled_ >= 0) {
    const auto& xs = cp.vector("fluid/interface_positions");
    const auto& vs = cp.vector("fluid/interface_velocities");
    const Eigen::Index n = coupled_surface_.num_nodes();
    if (xs.size() != 3 * n || vs.size() != 3 * n)
      throw std::runtime_error("fluid: checkpoint's coupled interface has " +
                               std::to_string(xs.size() / 3) + " nodes, the surface has " +
                               std::to_string(n));
    core::InterfaceData in;
    in.positions = Eigen::Map<const Eigen::Matrix3Xd>(xs.data(), 3, n);
    in.velocities = Eigen::Map<const Eigen::Matrix3Xd>(vs.data(), 3, n);
    set_coupled_interface(in);
  }
  active_.clear();
  active_n_.clear();
  recut(t_n_);
  active_n_ = active_;
  compute_monitors();
}

}  // namespace fsci::fluid::xfem

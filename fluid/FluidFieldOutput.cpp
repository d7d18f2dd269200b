// FluidField: nodal fields, XDMF output and checkpoints.
#include <stdexcept>

#include "core/fem/ShapeFunctions.hpp"
#include "core/io/Checkpoint.hpp"
#include "core/io/XdmfWriter.hpp"
#include "fluid/FluidField.hpp"

namespace fsci::fluid {

std::vector<double> FluidField::nodal_velocity() const {
  const int dim = cfg_.dim, nn = cfg_.mesh.num_nodes();
  std::vector<double> u(static_cast<size_t>(nn) * dim, 0.0);
  for (int n = 0; n < nn; ++n)
    for (int i = 0; i < dim; ++i) {
      const int d = dofs_.dof(0, n, i);
      if (d >= 0) u[n * dim + i] = x_[d];
    }
  return u;
}

std::vector<double> FluidField::nodal_pressure() const {
  const core::Mesh& mesh = cfg_.mesh;
  const int nn = mesh.num_nodes();
  std::vector<double> p(nn, 0.0);
  std::vector<char> done(nn, 0);
  for (int n = 0; n < nn; ++n) {
    const int d = dofs_.dof(1, n, 0);
    if (d >= 0) p[n] = x_[d], done[n] = 1;
  }
  // Taylor-Hood: the linear pressure evaluated at the cells' non-vertex nodes.
  double N[27];
  for (const auto& b : mesh.blocks) {
    const core::CellType lin = core::linear_cell_type(b.type);
    const int nv = core::cell_num_vertices(b.type), nc = core::cell_num_nodes(b.type);
    const auto ref = core::cell_reference_nodes(b.type);
    for (int c = 0; c < b.num_cells(); ++c) {
      auto nodes = b.cell(c);
      for (int a = nv; a < nc; ++a) {
        if (done[nodes[a]]) continue;
        core::shape_values(lin, ref.data() + 3 * a, N);
        double s = 0;
        for (int k = 0; k < nv; ++k) s += N[k] * x_[dofs_.dof(1, nodes[k], 0)];
        p[nodes[a]] = s;
        done[nodes[a]] = 1;
      }
    }
  }
  return p;
}

void FluidField::open_output(const std::string& dir, bool resume, double resume_time) {
  writer_ = std::make_unique<core::XdmfWriter>(
      dir, "fluid", cfg_.mesh, resume ? std::optional<double>(resume_time) : std::nullopt);
}

void FluidField::write_output(double t) {
  if (!writer_) return;
  std::vector<core::OutputField> point;
  for (const auto& f : cfg_.output_fields) {
    if (f == "velocity") point.push_back({"velocity", cfg_.dim, nodal_velocity()});
    if (f == "pressure") point.push_back({"pressure", 1, nodal_pressure()});
  }
  // ALE: the mesh displacement (ParaView: Warp By Vector shows the current configuration).
  if (ale())
    point.push_back(
        {"mesh_displacement", cfg_.dim, std::vector<double>(dm_.data(), dm_.data() + dm_.size())});
  writer_->write_step(t, point);
}

void FluidField::save(core::Checkpoint& cp) const {
  cp.vectors["fluid/x_n"] = x_n_;
  cp.vectors["fluid/x_nm1"] = x_nm1_;
  cp.vectors["fluid/udot_n"] = udot_n_;
  cp.scalars["fluid/t_n"] = t_n_;
  cp.scalars["fluid/dt_prev"] = dt_prev_;
  cp.scalars["fluid/steps_done"] = steps_done_;
  if (surface_.num_nodes() > 0) {
    cp.vectors["fluid/interface_velocity"] =
        Eigen::Map<const Eigen::VectorXd>(iface_velocity_.data(), iface_velocity_.size());
    cp.vectors["fluid/interface_position"] =
        Eigen::Map<const Eigen::VectorXd>(surface_.current.data(), surface_.current.size());
  }
  if (ale()) {
    cp.vectors["fluid/mesh_displacement_n"] = dm_n_;
    cp.vectors["fluid/mesh_displacement_nm1"] = dm_nm1_;
    cp.vectors["fluid/grid_velocity_n"] = wm_n_;
  }
  for (size_t m = 0; m < forces_.size(); ++m)
    for (int i = 0; i < 3; ++i)
      cp.scalars["fluid/force" + std::to_string(m) + "_" + std::to_string(i)] = forces_[m][i];
}

void FluidField::load(const core::Checkpoint& cp) {
  const auto& xn = cp.vector("fluid/x_n");
  if (xn.size() != dofs_.num_dofs())
    throw std::runtime_error("fluid: checkpoint has " + std::to_string(xn.size()) +
                             " DOFs, the field has " + std::to_string(dofs_.num_dofs()) +
                             " (different mesh or element?)");
  x_n_ = xn;
  x_nm1_ = cp.vector("fluid/x_nm1");
  udot_n_ = cp.vector("fluid/udot_n");
  auto scalar = [&](const std::string& k) {
    auto it = cp.scalars.find(k);
    if (it == cp.scalars.end()) throw std::runtime_error("fluid: checkpoint lacks '" + k + "'");
    return it->second;
  };
  t_n_ = t_new_ = scalar("fluid/t_n");
  dt_prev_ = scalar("fluid/dt_prev");
  steps_done_ = static_cast<int>(scalar("fluid/steps_done"));
  stokes_pending_ = cfg_.stokes_initial_guess && steps_done_ == 0;
  if (surface_.num_nodes() > 0) {
    const auto& v = cp.vector("fluid/interface_velocity");
    const auto& p = cp.vector("fluid/interface_position");
    if (v.size() != iface_velocity_.size() || p.size() != surface_.current.size())
      throw std::runtime_error("fluid: the checkpoint's interface has " +
                               std::to_string(v.size() / 3) + " nodes, the field's " +
                               std::to_string(surface_.num_nodes()));
    iface_velocity_ = Eigen::Map<const Eigen::Matrix3Xd>(v.data(), 3, surface_.num_nodes());
    surface_.current = Eigen::Map<const Eigen::Matrix3Xd>(p.data(), 3, surface_.num_nodes());
  }
  for (size_t m = 0; m < forces_.size(); ++m)
    for (int i = 0; i < 3; ++i)
      forces_[m][i] = scalar("fluid/force" + std::to_string(m) + "_" + std::to_string(i));
  x_ = x_n_;
  if (ale()) {
    dm_n_ = cp.vector("fluid/mesh_displacement_n");
    dm_nm1_ = cp.vector("fluid/mesh_displacement_nm1");
    wm_n_ = cp.vector("fluid/grid_velocity_n");
    has_hist_ = false;
    move_mesh(dm_n_);
    for (Eigen::Index k = 0; k < surface_.num_nodes(); ++k)
      for (int i = 0; i < cfg_.dim; ++i)
        surface_.current(i, k) = surface_.reference(i, k) + dm_n_[surface_.nodes[k] * cfg_.dim + i];
  }
}

}  // namespace fsci::fluid

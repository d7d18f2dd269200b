// FluidField: what the monolithic coupling asks of the ALE fluid (FluidField.hpp, "monolithic
// access"). The kernels are the field's own: the Jacobian over the free equations comes from
// evaluate(), the interface rows and columns from the same element matrices, the shape
// derivatives from central differences of the same element residual.
#include <stdexcept>

#include "fluid/FluidAssembler.hpp"
#include "fluid/FluidField.hpp"
#include "fluid/StaticCondensation.hpp"
#include "fluid/ale/MeshMotion.hpp"

namespace fsci::fluid {

void FluidField::check_monolithic() const {
  if (!ale())
    throw std::invalid_argument(
        "the monolithic coupling needs the ALE fluid (fields.fluid.mesh_motion: ale)");
  if (condensation_)
    throw std::invalid_argument(
        "the monolithic coupling needs the full fluid system "
        "(fields.fluid.element.static_condensation: false)");
  if (cfg_.linearization != Linearization::newton || cfg_.picard_iterations > 0)
    throw std::invalid_argument(
        "the monolithic coupling needs the fluid's Newton linearization "
        "(fields.fluid.nonlinear: linearization newton, no picard_iterations)");
  if (pressure_weights_.size() > 0)
    throw std::invalid_argument(
        "the monolithic coupling does not handle an enclosed fluid (velocity prescribed on the "
        "whole boundary)");
}

bool FluidField::set_mesh_motion(const Eigen::VectorXd& d, std::string* why) {
  if (!move_mesh(d, why)) return false;
  const int dim = cfg_.dim;
  for (Eigen::Index k = 0; k < surface_.num_nodes(); ++k)
    for (int i = 0; i < dim; ++i) {
      const int node = surface_.nodes[k];
      iface_velocity_(i, k) = grid_velocity_[dofs_.dof(0, node, i)];
      surface_.current(i, k) = surface_.reference(i, k) + d[node * dim + i];
    }
  set_interface_values();
  return true;
}

std::vector<int> FluidField::interface_dofs() const {
  std::vector<int> d;
  for (int n : surface_.nodes)
    for (int i = 0; i < cfg_.dim; ++i) d.push_back(dofs_.dof(0, n, i));
  return d;
}

std::vector<char> FluidField::interface_dofs_coupled() const {
  std::vector<char> c(static_cast<size_t>(surface_.num_nodes()) * cfg_.dim, 0);
  for (const auto& b : iface_dofs_) c[static_cast<size_t>(b.column) * cfg_.dim + b.component] = 1;
  return c;
}

void FluidField::apply_increment(const Eigen::VectorXd& dx, double scale) {
  // As Newton's System does; check_monolithic() excludes static condensation.
  for (size_t e = 0; e < free_dofs_.size(); ++e) x_[free_dofs_[e]] += scale * dx[e];
}

namespace {

FluidAssembler::State state_of(const Eigen::VectorXd& x, const Eigen::VectorXd* hist,
                               const Eigen::VectorXd& w, double t,
                               const std::vector<core::Expression>& body) {
  FluidAssembler::State s;
  s.x = &x;
  s.hist = hist;
  s.grid_velocity = &w;
  s.time = t;
  s.body = body.empty() ? nullptr : &body;
  return s;
}

}  // namespace

void FluidField::interface_cell_jacobians(CellBlocks& out) const {
  KernelParams kp = kp_;
  kp.newton = true;
  kp.convection = true;
  out.clear();
  assembler_->cell_jacobians(
      kp, state_of(x_, has_hist_ ? &hist_ : nullptr, grid_velocity_, t_new_, cfg_.body_force),
      iface_cells_, out);
}

void FluidField::shape_derivatives(CellBlocks& out) const {
  KernelParams kp = kp_;
  kp.newton = true;
  kp.convection = true;
  out.clear();
  assembler_->cell_shape_derivatives(
      kp, state_of(x_, has_hist_ ? &hist_ : nullptr, grid_velocity_, t_new_, cfg_.body_force),
      grid_velocity_factor(), out);
}

}  // namespace fsci::fluid

#include "fluid/FluidTimeScale.hpp"

#include <algorithm>
#include <cmath>

#include "core/mesh/CellLength.hpp"
#include "spdlog/fmt/fmt.h"

namespace fsci::fluid {

namespace {

// The largest speed the Dirichlet data prescribe at their nodes at the time t.
double largest_dirichlet_speed(const FluidConfig& c, double t) {
  double U = 0;
  for (const auto& bc : c.dirichlet)
    for (int n : bc.nodes) {
      double s = 0;
      for (const auto& v : bc.value)
        if (v) s += std::pow((*v)(c.mesh.node(n), t), 2);
      if (std::isfinite(s)) U = std::max(U, std::sqrt(s));
    }
  return U;
}

}  // namespace

FlowScale flow_scale(const FluidConfig& c, double t) {
  FlowScale f;
  f.speed = largest_dirichlet_speed(c, t);
  double lo[3], hi[3];
  c.mesh.bounding_box(lo, hi);
  for (int i = 0; i < c.mesh.dim; ++i) f.length = std::max(f.length, hi[i] - lo[i]);
  const double nu = c.viscosity / c.density;
  if (nu > 0) f.reynolds = f.speed * f.length / nu;
  return f;
}

std::optional<core::TimeScale> time_scale(const FluidConfig& c, double t_end) {
  if (c.scheme == TimeScheme::stationary) return std::nullopt;
  const double h = core::smallest_cell_length(c.mesh);
  const double nu = c.viscosity / c.density;
  if (!(h > 0) || !(nu > 0)) return std::nullopt;
  // The largest speed the input prescribes: Dirichlet velocities at their nodes at the start,
  // the middle and the end of the run, and the initial velocity at every node.
  double U = 0;
  for (double t : {c.t_start, 0.5 * (c.t_start + t_end), t_end})
    U = std::max(U, largest_dirichlet_speed(c, t));
  if (!c.initial_velocity.empty())
    for (int n = 0; n < c.mesh.num_nodes(); ++n) {
      double s = 0;
      for (const auto& v : c.initial_velocity) s += std::pow(v(c.mesh.node(n), c.t_start), 2);
      if (std::isfinite(s)) U = std::max(U, std::sqrt(s));
    }
  const double viscous = h * h / nu;
  core::TimeScale s{"fluid", fmt::format("viscous time h^2/nu = {:.3g}^2 / {:.3g}", h, nu),
                    viscous};
  if (U > 0 && h / U < viscous)
    s = {"fluid", fmt::format("convective time h/U = {:.3g} / {:.3g}", h, U), h / U};
  return s;
}

}  // namespace fsci::fluid

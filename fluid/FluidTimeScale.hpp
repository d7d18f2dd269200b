#pragma once
// The fluid's physical time scale, for the check of time.dt against it
// (core/time/TimeScale.hpp): the shorter of the convective time h/U (U the largest prescribed
// speed over [t_start, t_end], or initial speed) and the viscous time h^2/nu, h the smallest
// cell length. Stationary flow has none. And the Reynolds number U L / nu of the prescribed data
// at a time (U the largest Dirichlet speed, L the domain's largest extent), for the remedy a
// failed stationary solve names.
#include <optional>

#include "core/time/TimeScale.hpp"
#include "fluid/FluidConfig.hpp"

namespace fsci::fluid {

std::optional<core::TimeScale> time_scale(const FluidConfig& cfg, double t_end);

struct FlowScale {
  double speed = 0, length = 0, reynolds = 0;  // U, L, U L / nu
};
FlowScale flow_scale(const FluidConfig& cfg, double t);

}  // namespace fsci::fluid

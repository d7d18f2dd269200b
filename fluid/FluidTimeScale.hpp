#pragma once
// The fluid's physical time scale, for the check of time.dt against it
// (core/time/TimeScale.hpp): the shorter of the convective time h/U (U the largest prescribed
// speed over [t_start, t_end], or initial speed) and the viscous time h^2/nu, h the smallest
// cell length. Stationary flow has none.
#include <optional>

#include "core/time/TimeScale.hpp"
#include "fluid/FluidConfig.hpp"

namespace fsci::fluid {

std::optional<core::TimeScale> time_scale(const FluidConfig& cfg, double t_end);

}  // namespace fsci::fluid

#pragma once
// The structure's physical time scale, for the check of time.dt against it
// (core/time/TimeScale.hpp): a pressure (P-) wave, c = sqrt((lambda + 2 mu) / rho), crossing the
// smallest cell of a body. Statics have none (t is a load parameter).
#include <optional>

#include "core/time/TimeScale.hpp"
#include "structure/StructureConfig.hpp"

namespace fsci::structure {

std::optional<core::TimeScale> time_scale(const StructureConfig& cfg);

}  // namespace fsci::structure

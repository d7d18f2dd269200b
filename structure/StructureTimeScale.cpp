#include "structure/StructureTimeScale.hpp"

#include <cmath>

#include "core/mesh/CellLength.hpp"
#include "spdlog/fmt/fmt.h"

namespace fsci::structure {

std::optional<core::TimeScale> time_scale(const StructureConfig& c) {
  if (!c.dynamic) return std::nullopt;
  std::optional<core::TimeScale> best;
  for (const auto& b : c.bodies) {
    const ElasticConstants& e = b.material.elastic;
    const double rho = b.material.density;
    const double h = core::smallest_cell_length(b.mesh);
    const double modulus = e.lame_lambda() + 2 * e.shear_modulus();
    if (!(rho > 0) || !(h > 0) || !(modulus > 0) || !std::isfinite(modulus)) continue;
    const double wave = std::sqrt(modulus / rho);
    const double t = h / wave;
    if (best && best->seconds <= t) continue;
    best = core::TimeScale{
        "structure",
        fmt::format(
            "a pressure wave crossing the smallest cell of body '{}', h/c = {:.3g} / {:.3g}",
            b.name, h, wave),
        t};
  }
  return best;
}

}  // namespace fsci::structure

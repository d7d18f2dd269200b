#include "core/time/TimeScale.hpp"

#include "spdlog/fmt/fmt.h"

namespace fsci::core {

DtCheck check_dt(const TimeScale& s, double dt) {
  DtCheck c;
  if (!(s.seconds > 0) || dt >= kDtWarnFraction * s.seconds) return c;
  const double ratio = dt / s.seconds;
  c.reject = ratio < kDtRejectFraction;
  c.message = fmt::format(
      "dt = {:.3g} is {:.2g} of the {}'s time scale ({} = {:.3g}){}; a dt of 0.01 to 1 times "
      "the scale (e.g. {:.2g}) resolves the {}",
      dt, ratio, s.field, s.what, s.seconds,
      c.reject ? fmt::format(", below the {:.0e} at which one step changes the state by less than "
                             "round-off can follow",
                             kDtRejectFraction)
               : fmt::format(", so the run takes {:.2g} steps for what one step of that size "
                             "resolves",
                             1 / ratio),
      0.1 * s.seconds, s.field);
  return c;
}

}  // namespace fsci::core

#pragma once
// A field's physical time scale (the structure's wave transit time through its smallest cell,
// the fluid's convective h/U and viscous h^2/nu), so that a time step far below it is caught
// before the run: at dt/scale < kDtWarnFraction the run is warned (it takes ten thousand steps
// for what one step resolves), at dt/scale < kDtRejectFraction it is rejected — the change of
// the state over one step is then within about 1e-6 of round-off in the time derivative
// (relative increments of 1e-10 against 1e-16 precision), and the stiffness or viscous terms fall
// below round-off against the inertia (their ratio goes with (dt/scale)^2 or dt/scale).
//
//   for (const TimeScale& s : kind->time_scales(parsed)) check_dt(s, dt) -> warning / error text
#include <optional>
#include <string>

namespace fsci::core {

struct TimeScale {
  std::string field;  // "structure", "fluid"
  std::string what;   // "a pressure wave crossing the smallest cell, h/c = 0.1 / 1.6e+03"
  double seconds = 0;
};

constexpr double kDtWarnFraction = 1e-4;
constexpr double kDtRejectFraction = 1e-10;

struct DtCheck {
  bool reject = false;
  std::string message;  // empty: dt is fine against the scale
};

// What to say about time step dt against scale s (nothing when dt >= kDtWarnFraction * s).
DtCheck check_dt(const TimeScale& s, double dt);

}  // namespace fsci::core

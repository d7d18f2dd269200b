#include "core/time/TimeLoop.hpp"

#include <chrono>
#include <cmath>

#include "core/log/Log.hpp"
#include "spdlog/fmt/fmt.h"

namespace fsci::core {

namespace {
// Wall times with two or three significant digits: "0.0042 s", "3.1 s", "2m05s", "1h07m".
std::string format_seconds(double s) {
  char buf[64];
  if (s < 1)
    std::snprintf(buf, sizeof buf, "%.2g s", s);
  else if (s < 60)
    std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s) / 3600,
                  (static_cast<int>(s) % 3600) / 60);
  return buf;
}
}  // namespace

double next_dt(const TimeLoopParams& p, double h, int iterations) {
  if (p.adaptive()) {
    if (!(h > 0)) return p.dt;
    const double top = p.largest_dt();
    if (iterations > p.easy_iterations) return std::min(h, top);
    // A step that lands within round-off of the largest one is the largest one.
    const double grown = h * p.grow_factor;
    return grown >= top * (1 - 1e-12) ? top : grown;
  }
  if (!(h > 0) || h >= p.dt * (1 - 1e-12)) return p.dt;
  return std::min(p.dt, h / p.cutback_factor);
}

TimeLoopResult run_time_loop(const TimeLoopParams& p, TimeStepper& stepper, int steps_done,
                             double t_start, const std::string& log_name, double dt_start) {
  auto log = logger(log_name);
  TimeLoopResult res;
  res.last_step = steps_done;
  res.last_time = t_start;
  const auto wall0 = std::chrono::steady_clock::now();
  const double span = p.end - t_start;
  // Tolerance so that accumulated round-off does not produce an extra sliver step.
  const double eps = 1e-10 * std::max(std::abs(p.dt), 1e-300);
  double t = t_start, dt = dt_start > 0 ? std::min(dt_start, p.largest_dt()) : p.dt;
  int step = steps_done, consecutive_cuts = 0;
  while (t < p.end - eps) {
    // A failed step was restored before coming back here, so stopping keeps the last good state.
    if (const int sig = stepper.stop_requested()) {
      res.stop_signal = sig;
      res.failure = "stopped on request after step " + std::to_string(step);
      return res;
    }
    double h = std::min(dt, p.end - t);
    if (p.end - t - h < eps) h = p.end - t;
    StepOutcome out = stepper.try_step(step + 1, t, h);
    if (!out.converged) {
      stepper.restore();
      // Stopped inside the step (a Newton that polls the signal) or during a failing one: the
      // last accepted state stands, no cut-back is tried.
      if (const int sig = stepper.stop_requested()) {
        res.stop_signal = sig;
        res.failure = "stopped on request during step " + std::to_string(step + 1) +
                      " (rolled back to step " + std::to_string(step) + ")";
        log->warn("step {} at t = {:.6g} rolled back: {}", step + 1, t, out.failure);
        return res;
      }
      const double h_new = h * p.cutback_factor;
      if (consecutive_cuts >= p.max_cutbacks || h_new < p.dt_min) {
        res.failure = fmt::format("step {} from t = {:.6g} with dt = {:.6g} failed: {}", step + 1,
                                  t, h, out.failure);
        if (p.max_cutbacks > 0)
          res.failure += " (after " + std::to_string(consecutive_cuts) + " cut-backs)";
        log->error("{}", res.failure);
        return res;
      }
      ++consecutive_cuts;
      ++res.cutbacks;
      dt = h_new;
      log->warn("step {} at t = {:.6g} failed ({}); cutting dt to {:.4g}", step + 1, t, out.failure,
                dt);
      continue;
    }
    ++step;
    t = (std::abs(t + h - p.end) < eps) ? p.end : t + h;
    // Grow back after a cut-back, or adapt, from the step taken (a step cut short by the end
    // time plans as a restart from its checkpoint would).
    dt = next_dt(p, h, out.iterations);
    stepper.planned_dt(dt);
    stepper.accept(step, t, h);
    res.last_step = step;
    res.last_time = t;
    consecutive_cuts = 0;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double done = (t - t_start) / span;
    // The last step says "done", not "ETA 0.0 s".
    const bool last = !(t < p.end - eps);
    const std::string eta =
        last ? "done" : "ETA " + format_seconds(done > 0 ? wall * (1 - done) / done : 0);
    log->info("step {:5d}  t = {:<10.6g} iterations {:3d}  wall {}  {}", step, t, out.iterations,
              format_seconds(wall), eta);
    if (p.max_steps > 0 && step - steps_done >= p.max_steps) break;
  }
  res.completed = true;
  return res;
}

}  // namespace fsci::core

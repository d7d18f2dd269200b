#pragma once
// Fixed-step time (or load-step) loop with optional step cut-back on non-convergence.
//
// The stepper tries a step; when it fails and cut-backs are allowed the loop restores the
// stepper, shrinks dt by `cutback_factor` and tries again, up to `max_cutbacks` times in a row,
// never below dt_min; after a successful reduced step dt grows back towards the nominal dt.
// Adaptive stepping (easy_iterations > 0, `time.adapt`): dt grows by grow_factor after a step
// that converged in at most easy_iterations iterations, up to dt_max, and stays after a harder
// one; a failed step is cut back as above. Before accepting a step the loop tells the stepper
// the dt it will try next (planned_dt), so that a checkpoint can hold it and a restart continues
// with the same steps.
// Each accepted step logs a progress line: step, time, iterations, wall time and ETA.
// Between steps the loop asks the stepper whether to stop (a signal, core/util/StopSignal.hpp):
// the step in progress is finished, or rolled back if it failed (or was stopped from inside, by a
// Newton that polls the signal), and no further step starts.
#include <functional>
#include <string>

namespace fsci::core {

struct TimeLoopParams {
  double start = 0.0, end = 1.0, dt = 1.0;
  int max_cutbacks = 0;
  double cutback_factor = 0.5;
  double dt_min = 0.0;
  int easy_iterations = 0;  // > 0: adaptive (see above)
  double grow_factor = 1.5;
  double dt_max = 0.0;  // adaptive: the largest dt (0: dt)
  int max_steps = 0;     // > 0: the loop completes after this many steps of this run (--steps)

  bool adaptive() const { return easy_iterations > 0; }
  double largest_dt() const { return adaptive() && dt_max > 0 ? dt_max : dt; }
};

struct StepOutcome {
  bool converged = false;
  int iterations = 0;   // for the progress line (Newton or coupling iterations)
  std::string failure;  // why, when not converged
};

class TimeStepper {
 public:
  virtual ~TimeStepper() = default;
  // Advance from t to t + dt (step number `step`, 1-based).
  virtual StepOutcome try_step(int step, double t, double dt) = 0;
  // Undo a failed try_step: back to the state at time t.
  virtual void restore() = 0;
  // The step is accepted: commit history, write output, monitor, checkpoint.
  virtual void accept(int step, double t_new, double dt) = 0;
  // Just before accept(): the dt the loop will try for the next step.
  virtual void planned_dt(double /*dt_next*/) {}
  // Polled before each try: nonzero (the signal number) stops the loop at the last accepted step.
  virtual int stop_requested() const { return 0; }
};

struct TimeLoopResult {
  bool completed = false;
  int last_step = 0;     // last accepted step
  double last_time = 0;  // time of the last accepted step
  int cutbacks = 0;
  std::string failure;  // where and why it stopped
  int stop_signal = 0;  // nonzero: stopped on request (TimeStepper::stop_requested) at last_step
};

// The dt the loop tries after accepting a step of length h that took `iterations`:
// fixed stepping: params.dt, or, after a reduced step (a cut-back), h grown back by
// 1 / cutback_factor, never above params.dt; adaptive: h * grow_factor if iterations <=
// easy_iterations (never above largest_dt()), else h.
double next_dt(const TimeLoopParams& params, double h, int iterations = 0);

// Runs from (steps_done, t_start) to params.end; the first step tries dt_start (0: params.dt).
// A restart passes the checkpoint's step and time and the dt the loop had planned (see
// planned_dt), so a run that was cut back or adapted continues with the step the uninterrupted
// run would have taken.
TimeLoopResult run_time_loop(const TimeLoopParams& params, TimeStepper& stepper, int steps_done = 0,
                             double t_start = 0.0, const std::string& log_name = "core.time",
                             double dt_start = 0.0);

}  // namespace fsci::core

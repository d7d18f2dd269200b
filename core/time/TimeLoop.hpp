#pragma once
// Fixed-step time (or load-step) loop with optional step cut-back on non-convergence.
//
// The stepper tries a step; when it fails and cut-backs are allowed the loop restores the
// stepper, shrinks dt by `cutback_factor` and tries again, up to `max_cutbacks` times in a row,
// never below dt_min; after a successful reduced step dt grows back towards the nominal dt.
// Each accepted step logs a progress line: step, time, iterations, wall time and ETA.
// Between steps the loop asks the stepper whether to stop (a signal, core/util/StopSignal.hpp):
// the step in progress is finished, or rolled back if it failed, and no further step starts.
#include <functional>
#include <string>

namespace fsci::core {

struct TimeLoopParams {
  double start = 0.0, end = 1.0, dt = 1.0;
  int max_cutbacks = 0;
  double cutback_factor = 0.5;
  double dt_min = 0.0;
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

// The dt the loop tries after accepting a step of length h: params.dt, or, after a reduced
// step (a cut-back), h grown back by 1 / cutback_factor, never above params.dt.
double next_dt(const TimeLoopParams& params, double h);

// Runs from (steps_done, t_start) to params.end; the first step tries dt_start (0: params.dt).
// A restart passes the checkpoint's step and time and dt_start = next_dt(params, its dt), so a
// run that was cut back continues with the step the uninterrupted run would have taken.
TimeLoopResult run_time_loop(const TimeLoopParams& params, TimeStepper& stepper, int steps_done = 0,
                             double t_start = 0.0, const std::string& log_name = "core.time",
                             double dt_start = 0.0);

}  // namespace fsci::core

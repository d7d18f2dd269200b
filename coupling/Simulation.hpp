#pragma once
// Runs a scene: output folder, resolved config, logs, monitor, the time loop over the fields,
// output and checkpoint cadence, restart, and the exit status.
//
//   RunOptions o; o.config = "configs/cooks-membrane.yaml"; o.output_dir = "out/cook";
//   int code = run_simulation(o);   // 0 success, 1 bad input, 2 run failed
//
// Output folder (default out/<scene>): config.yaml (resolved), run.log, monitor.csv,
// <field>.xdmf/.h5, checkpoint.h5. A failing run logs where and why, writes the last good state
// (fields and checkpoint) and returns 2. SIGINT/SIGTERM (core/util/StopSignal.hpp) stop it after
// the current step with a checkpoint of that step and return 128 + the signal number.
#include <string>
#include <vector>

namespace fsci::coupling {

struct RunOptions {
  std::string config;
  std::string output_dir;              // "" = out/<scene>
  std::vector<std::string> overrides;  // "a.b=c"
  bool restart = false;
  int max_steps = 0;  // > 0: stop after this many steps (a checkpoint of the last one is written)
  bool check_only = false;
  bool quiet = false, verbose = false;
};

int run_simulation(const RunOptions& options);

}  // namespace fsci::coupling

#pragma once
// A run stops cleanly on SIGINT (Ctrl-C) or SIGTERM (a batch system's kill). The first signal is
// only recorded: the time loop finishes the step it is in (or rolls it back if it fails), the
// run writes a checkpoint, flushes run.log and the monitor, says so and exits with 128 + the
// signal number (130, 143). A second signal stops the process at once with the same exit code;
// the checkpoint on disk is the last complete one (checkpoints are written by rename).
//
//   install_stop_handlers();           // once, when a run starts
//   while (...) { if (stop_signal()) break; ... }
namespace fsci::core {

void install_stop_handlers();
// 0 while no stop was requested, else the signal number (SIGINT or SIGTERM).
int stop_signal();
// "SIGINT", "SIGTERM", or "signal N".
const char* signal_name(int signal);

}  // namespace fsci::core

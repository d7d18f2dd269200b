#pragma once
// A run stops cleanly on SIGINT (Ctrl-C) or SIGTERM (a batch system's kill). The first signal is
// only recorded: Newton stops at the end of the iteration it is in, so the step in progress is
// kept if it has converged and rolled back otherwise (the time loop starts no further step); the
// run writes a checkpoint, flushes run.log and the monitor, says so and exits with 128 + the
// signal number (130, 143). A second signal stops the process at once with the same exit code;
// the checkpoint on disk is the last complete one (checkpoints are written by rename).
//
//   install_stop_handlers();           // once, when a run starts
//   while (...) { if (stop_signal()) break; ... }   // the time loop, core::NewtonSolver
namespace fsci::core {

void install_stop_handlers();
// 0 while no stop was requested, else the signal number (SIGINT or SIGTERM).
int stop_signal();
// Forgets a recorded stop (tests that raise a signal themselves; a run never clears one).
void clear_stop_signal();
// "SIGINT", "SIGTERM", or "a signal".
const char* signal_name(int signal);

}  // namespace fsci::core

#include "core/util/StopSignal.hpp"

#include <unistd.h>

#include <csignal>
#include <cstring>

namespace fsci::core {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

void say(const char* text) {
  // write(2) is async-signal-safe; its result cannot be acted on inside a handler.
  const ssize_t n = write(STDERR_FILENO, text, std::strlen(text));
  (void)n;
}

extern "C" void on_stop_signal(int sig) {
  if (g_stop_signal != 0) {
    say("\nfsci: second interrupt: stopping at once; the last checkpoint written is kept\n");
    _exit(128 + sig);
  }
  g_stop_signal = sig;
  say(sig == SIGINT
          ? "\nfsci: interrupt (SIGINT): stopping at the end of the current Newton iteration (the "
            "step is kept if it has converged, else rolled back), then writing a checkpoint "
            "(interrupt again to stop at once)\n"
          : "\nfsci: SIGTERM: stopping at the end of the current Newton iteration (the step is "
            "kept if it has converged, else rolled back), then writing a checkpoint\n");
}

}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  // Restart interrupted system calls: a signal must not turn a file write into an error.
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int stop_signal() {
  return g_stop_signal;
}

void clear_stop_signal() {
  g_stop_signal = 0;
}

const char* signal_name(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "a signal";
  }
}

}  // namespace fsci::core

#pragma once
// One logger per component, named like "structure.newton" or "coupling.aitken"; all share the
// sinks set up by configure_logging(): the console on stderr (info and above unless quiet) and,
// once a run has an output folder, `run.log` there (debug and above). Lines logged before
// log_to_file() (the scene set-up) are kept and written to run.log first, so the file holds
// every console line. The result summary of a run goes to stdout with log_result().
#include <spdlog/spdlog.h>

#include <memory>
#include <string>

namespace fsci::core {

std::shared_ptr<spdlog::logger> logger(const std::string& component);

enum class ConsoleLevel { quiet, normal, verbose };
void configure_logging(ConsoleLevel console);
// Adds (or replaces) the run.log sink; `append` keeps the old content (restart).
void log_to_file(const std::string& path, bool append);
void flush_logs();
// A line of the run's result (what it computed): stdout, even when quiet, and run.log.
void log_result(const std::string& line);

}  // namespace fsci::core

#include "core/log/Log.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include <cstdio>
#include <mutex>
#include <vector>

namespace fsci::core {

namespace {
struct Registry {
  std::mutex mutex;
  std::shared_ptr<spdlog::sinks::sink> console;
  std::shared_ptr<spdlog::sinks::sink> file;
  // Until run.log opens: what it would have received (bounded; set-up logs a few dozen lines).
  std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> pending;
  bool file_opened = false;
  std::vector<std::shared_ptr<spdlog::logger>> loggers;
  spdlog::level::level_enum console_level = spdlog::level::info;
};
Registry& registry() {
  static Registry r;
  return r;
}
std::vector<spdlog::sink_ptr> current_sinks(Registry& r) {
  std::vector<spdlog::sink_ptr> s;
  if (!r.console) {
    r.console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    r.console->set_pattern("%^[%l]%$ %n: %v");
    r.console->set_level(r.console_level);
  }
  s.push_back(r.console);
  if (!r.file_opened && !r.pending) {
    r.pending = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(4096);
    r.pending->set_level(spdlog::level::debug);
  }
  if (r.file) s.push_back(r.file);
  if (r.pending) s.push_back(r.pending);
  return s;
}
void rebind(Registry& r) {
  auto sinks = current_sinks(r);
  for (auto& l : r.loggers) l->sinks() = sinks;
}
}  // namespace

std::shared_ptr<spdlog::logger> logger(const std::string& component) {
  auto& r = registry();
  std::lock_guard lock(r.mutex);
  for (auto& l : r.loggers)
    if (l->name() == component) return l;
  auto sinks = current_sinks(r);
  auto l = std::make_shared<spdlog::logger>(component, sinks.begin(), sinks.end());
  l->set_level(spdlog::level::debug);
  l->flush_on(spdlog::level::warn);
  r.loggers.push_back(l);
  return l;
}

void configure_logging(ConsoleLevel console) {
  auto& r = registry();
  std::lock_guard lock(r.mutex);
  r.console_level = console == ConsoleLevel::quiet     ? spdlog::level::warn
                    : console == ConsoleLevel::verbose ? spdlog::level::debug
                                                       : spdlog::level::info;
  current_sinks(r);
  r.console->set_level(r.console_level);
}

void log_to_file(const std::string& path, bool append) {
  auto& r = registry();
  std::lock_guard lock(r.mutex);
  auto f = std::make_shared<spdlog::sinks::basic_file_sink_mt>(path, !append);
  f->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %n: %v");
  f->set_level(spdlog::level::debug);
  if (r.pending) {
    for (const auto& m : r.pending->last_raw()) f->log(m);
    r.pending.reset();
  }
  r.file_opened = true;
  r.file = f;
  rebind(r);
}

void flush_logs() {
  auto& r = registry();
  std::lock_guard lock(r.mutex);
  for (auto& l : r.loggers) l->flush();
}

void log_result(const std::string& line) {
  auto& r = registry();
  std::lock_guard lock(r.mutex);
  std::fputs(line.c_str(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);
  const spdlog::details::log_msg msg("fsci", spdlog::level::info, line);
  if (r.file) {
    r.file->log(msg);
    r.file->flush();
  } else if (r.pending) {
    r.pending->log(msg);
  }
}

}  // namespace fsci::core

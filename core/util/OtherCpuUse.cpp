#include "core/util/OtherCpuUse.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

namespace fsci::core {

namespace {

double self_cpu_seconds() {
  rusage ru{};
  if (getrusage(RUSAGE_SELF, &ru) != 0) return 0.0;
  auto s = [](const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  return s(ru.ru_utime) + s(ru.ru_stime);
}

bool read_proc_stat(std::string& out) {
  std::ifstream f("/proc/stat");
  if (!f) return false;
  std::ostringstream s;
  s << f.rdbuf();
  out = s.str();
  return true;
}

double ticks_per_second() {
  const long t = sysconf(_SC_CLK_TCK);
  return t > 0 ? static_cast<double>(t) : 100.0;
}

}  // namespace

CpuTicks parse_proc_stat(const std::string& text, const std::vector<int>& cpus) {
  const std::set<int> wanted(cpus.begin(), cpus.end());
  CpuTicks t;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.size() < 4 || line.compare(0, 3, "cpu") != 0 || line[3] < '0' || line[3] > '9')
      continue;  // the aggregate "cpu " line and everything else
    std::istringstream in(line.substr(3));
    int cpu = -1;
    in >> cpu;
    if (!wanted.count(cpu)) continue;
    // user nice system idle iowait irq softirq steal (guest time is already in user)
    double v[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (double& x : v) in >> x;
    const double idle = v[3] + v[4];
    const double busy = v[0] + v[1] + v[2] + v[5] + v[6] + v[7];
    t.busy += busy;
    t.total += busy + idle;
  }
  return t;
}

OtherCpuUse::OtherCpuUse(std::vector<int> cpus) : cpus_(std::move(cpus)) {
  std::string text;
  if (read_proc_stat(text)) {
    ticks_ = parse_proc_stat(text, cpus_);
    self_ = self_cpu_seconds();
    valid_ = ticks_.total > 0.0;
  }
}

std::optional<double> OtherCpuUse::others(const CpuTicks& begin, const CpuTicks& end,
                                          double self_begin, double self_end, int num_cpus,
                                          double ticks_per_second) {
  if (num_cpus < 1) return std::nullopt;
  const double elapsed_ticks = (end.total - begin.total) / num_cpus;  // per CPU: wall time
  if (elapsed_ticks < min_interval() * ticks_per_second) return std::nullopt;
  const double self_ticks = (self_end - self_begin) * ticks_per_second;
  const double other_ticks = (end.busy - begin.busy) - self_ticks;
  return std::max(0.0, other_ticks / elapsed_ticks);
}

std::optional<double> OtherCpuUse::since_last() {
  std::string text;
  if (!read_proc_stat(text)) return std::nullopt;
  const CpuTicks now = parse_proc_stat(text, cpus_);
  const double self = self_cpu_seconds();
  if (!valid_) {
    ticks_ = now;
    self_ = self;
    valid_ = now.total > 0.0;
    return std::nullopt;
  }
  const auto r =
      others(ticks_, now, self_, self, static_cast<int>(cpus_.size()), ticks_per_second());
  if (r) {  // else the interval goes on
    ticks_ = now;
    self_ = self;
  }
  return r;
}

}  // namespace fsci::core

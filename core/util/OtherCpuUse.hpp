#pragma once
// How much of this process's CPUs other work used over an interval: the busy time of the CPUs
// in the affinity mask (/proc/stat: user, nice, system, irq, softirq, steal) minus this
// process's own CPU time (getrusage), in cores. Two threads of a fork-join BLAS on two cores
// that a compiler or another job also wants wait for each other at every call; this is what
// tells `auto` not to start them (ThreadPools.hpp).
//
// Calling order: OtherCpuUse use(cpus) starts the first interval; use.since_last() ends it and
// starts the next. Intervals shorter than min_interval() give no answer (the kernel counts CPU
// time in ticks of 10 ms): the interval then goes on until the next call.
#include <optional>
#include <string>
#include <vector>

namespace fsci::core {

// Busy and total ticks of the listed CPUs, from the text of /proc/stat ("cpuN user nice system
// idle iowait irq softirq steal ..."). CPUs not listed in the text count nothing.
struct CpuTicks {
  double busy = 0.0, total = 0.0;
};
CpuTicks parse_proc_stat(const std::string& text, const std::vector<int>& cpus);

class OtherCpuUse {
 public:
  explicit OtherCpuUse(std::vector<int> cpus);
  // Cores' worth of CPU time others used on the CPUs since the interval began (>= 0); nothing
  // when the interval was too short or /proc/stat is unreadable.
  std::optional<double> since_last();
  static constexpr double min_interval() { return 0.2; }  // seconds

  // The arithmetic behind since_last(), for tests: ticks of the CPUs and of this process
  // (its CPU seconds times ticks_per_second) over one interval.
  static std::optional<double> others(const CpuTicks& begin, const CpuTicks& end, double self_begin,
                                      double self_end, int num_cpus, double ticks_per_second);

 private:
  std::vector<int> cpus_;
  CpuTicks ticks_;
  double self_ = 0.0;  // this process's CPU seconds at the interval's start
  bool valid_ = false;
};

}  // namespace fsci::core

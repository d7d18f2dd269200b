#pragma once
// The cores this process may use: the CPUs in its affinity mask (taskset, a batch system's
// binding, a container's cpuset), further limited by a cgroup CPU quota (a container's or a
// systemd unit's `cpu.max`, cgroup v1's `cpu.cfs_quota_us`). Not the machine's core count: a
// job bound to 2 of 64 cores that starts 64 threads runs 32 times oversubscribed.
//
// Calling order: usable_cores() at any time (it reads the kernel's view each call);
// cgroup_cpu_quota() is the parser behind it, exposed so tests can feed it files.
#include <string>
#include <vector>

namespace fsci::core {

struct UsableCores {
  int count = 1;       // min(affinity, quota rounded up), at least 1
  int affinity = 1;    // CPUs in the affinity mask
  double quota = 0.0;  // cgroup CPU quota in cores; 0 when there is none
  // "2 (affinity mask 0-1, no cgroup CPU quota)"
  std::string describe() const;
  std::string affinity_list;  // the mask as a CPU list, "0-1"
  std::vector<int> cpus;      // the mask's CPU numbers
};

UsableCores usable_cores();

// The smallest CPU quota (in cores) on the path of the process's cgroup, read below
// `cgroup_root` (normally /sys/fs/cgroup) for the cgroup named in `proc_self_cgroup` (the text
// of /proc/self/cgroup). Handles cgroup v2 (`0::/path`, file cpu.max: "max 100000" or
// "150000 100000") and v1 (a line naming the cpu controller, files cpu.cfs_quota_us and
// cpu.cfs_period_us under the controller's mount). 0 when no quota is set or nothing is readable.
double cgroup_cpu_quota(const std::string& cgroup_root, const std::string& proc_self_cgroup);

}  // namespace fsci::core

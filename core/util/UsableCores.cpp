#include "core/util/UsableCores.hpp"

#include <sched.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

namespace fsci::core {

namespace {

bool read_text(const std::string& path, std::string& out) {
  std::ifstream f(path);
  if (!f) return false;
  std::ostringstream s;
  s << f.rdbuf();
  out = s.str();
  return true;
}

// "/a/b" -> {"/a/b", "/a", ""}: a quota set on any ancestor limits the process too.
std::vector<std::string> self_and_ancestors(std::string path) {
  while (!path.empty() && path.back() == '/') path.pop_back();
  std::vector<std::string> out;
  for (;;) {
    out.push_back(path);
    if (path.empty()) break;
    const auto slash = path.rfind('/');
    path = slash == std::string::npos ? std::string() : path.substr(0, slash);
  }
  return out;
}

// cgroup v2 cpu.max: "max 100000" (no quota) or "<quota> <period>" in microseconds.
double quota_v2(const std::string& dir) {
  std::string text;
  if (!read_text(dir + "/cpu.max", text)) return 0.0;
  std::istringstream in(text);
  std::string quota;
  double period = 0.0;
  if (!(in >> quota >> period) || quota == "max" || period <= 0.0) return 0.0;
  try {
    const double q = std::stod(quota);
    return q > 0.0 ? q / period : 0.0;
  } catch (const std::exception&) {
    return 0.0;
  }
}

// cgroup v1: cpu.cfs_quota_us (-1: none) over cpu.cfs_period_us.
double quota_v1(const std::string& dir) {
  std::string q, p;
  if (!read_text(dir + "/cpu.cfs_quota_us", q) || !read_text(dir + "/cpu.cfs_period_us", p))
    return 0.0;
  try {
    const double quota = std::stod(q), period = std::stod(p);
    return quota > 0.0 && period > 0.0 ? quota / period : 0.0;
  } catch (const std::exception&) {
    return 0.0;
  }
}

double min_positive(double a, double b) {
  if (a <= 0.0) return b;
  if (b <= 0.0) return a;
  return std::min(a, b);
}

std::string cpu_list(const std::vector<int>& cpus) {
  std::string s;
  for (size_t i = 0; i < cpus.size();) {
    size_t j = i;
    while (j + 1 < cpus.size() && cpus[j + 1] == cpus[j] + 1) ++j;
    if (!s.empty()) s += ',';
    s += std::to_string(cpus[i]);
    if (j > i) s += '-' + std::to_string(cpus[j]);
    i = j + 1;
  }
  return s;
}

}  // namespace

double cgroup_cpu_quota(const std::string& cgroup_root, const std::string& proc_self_cgroup) {
  double quota = 0.0;
  std::istringstream lines(proc_self_cgroup);
  std::string line;
  while (std::getline(lines, line)) {
    // "hierarchy-id:controllers:path"; the path may itself contain ':'.
    const auto a = line.find(':');
    const auto b = a == std::string::npos ? a : line.find(':', a + 1);
    if (b == std::string::npos) continue;
    const std::string controllers = line.substr(a + 1, b - a - 1);
    const std::string path = line.substr(b + 1);
    if (controllers.empty()) {  // cgroup v2: one unified hierarchy
      for (const auto& p : self_and_ancestors(path))
        quota = min_positive(quota, quota_v2(cgroup_root + p));
      continue;
    }
    std::vector<std::string> names;
    std::istringstream c(controllers);
    for (std::string n; std::getline(c, n, ',');) names.push_back(n);
    if (std::find(names.begin(), names.end(), "cpu") == names.end()) continue;
    for (const std::string& mount : {controllers, std::string("cpu")})
      for (const auto& p : self_and_ancestors(path))
        quota = min_positive(quota, quota_v1(cgroup_root + "/" + mount + p));
  }
  return quota;
}

UsableCores usable_cores() {
  UsableCores u;
  std::vector<int> cpus;
  const int max_cpus = 4096;
  cpu_set_t* set = CPU_ALLOC(max_cpus);
  const size_t size = CPU_ALLOC_SIZE(max_cpus);
  if (set && sched_getaffinity(0, size, set) == 0) {
    for (int i = 0; i < max_cpus; ++i)
      if (CPU_ISSET_S(i, size, set)) cpus.push_back(i);
  }
  if (set) CPU_FREE(set);
  if (cpus.empty()) {  // no mask readable: fall back to the online CPUs
    const int n = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    for (int i = 0; i < n; ++i) cpus.push_back(i);
  }
  u.affinity = static_cast<int>(cpus.size());
  u.affinity_list = cpu_list(cpus);
  u.cpus = cpus;
  std::string self;
  if (read_text("/proc/self/cgroup", self)) u.quota = cgroup_cpu_quota("/sys/fs/cgroup", self);
  u.count = u.affinity;
  if (u.quota > 0.0) u.count = std::min(u.count, static_cast<int>(std::ceil(u.quota - 1e-9)));
  u.count = std::max(1, u.count);
  return u;
}

std::string UsableCores::describe() const {
  std::ostringstream s;
  s << count << " (affinity mask " << affinity_list << ", ";
  if (quota > 0.0)
    s << "cgroup CPU quota " << quota << " cores)";
  else
    s << "no cgroup CPU quota)";
  return s.str();
}

}  // namespace fsci::core

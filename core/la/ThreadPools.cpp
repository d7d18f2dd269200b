#include "core/la/ThreadPools.hpp"

#include <dlfcn.h>

#include <cmath>
#include <mutex>
#include <optional>
#include <sstream>

#include "core/log/Log.hpp"
#include "core/util/OtherCpuUse.hpp"

namespace fsci::core {

namespace {

// The libraries' entry points, looked up in the process (they come with CHOLMOD's and
// UMFPACK's dependencies; fsci links neither OpenBLAS nor an OpenMP runtime itself).
struct Entry {
  void (*openblas_set_num_threads)(int) = nullptr;
  int (*openblas_get_num_threads)() = nullptr;
  char* (*openblas_get_config)() = nullptr;
  int (*openblas_get_parallel)() = nullptr;  // 0 sequential, 1 pthreads, 2 OpenMP
  void (*omp_set_num_threads)(int) = nullptr;
  void (*omp_set_dynamic)(int) = nullptr;
  int (*omp_get_max_threads)() = nullptr;
  int (*omp_get_dynamic)() = nullptr;
  ThreadRuntimes runtimes;
};

template <class F>
void find(F& f, const char* name) {
  f = reinterpret_cast<F>(dlsym(RTLD_DEFAULT, name));
}

std::string library_of(void* symbol) {
  Dl_info info{};
  if (!symbol || !dladdr(symbol, &info) || !info.dli_fname) return "unknown library";
  const std::string path = info.dli_fname;
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

const Entry& entry() {
  static const Entry e = [] {
    Entry x;
    find(x.openblas_set_num_threads, "openblas_set_num_threads");
    find(x.openblas_get_num_threads, "openblas_get_num_threads");
    find(x.openblas_get_config, "openblas_get_config");
    find(x.openblas_get_parallel, "openblas_get_parallel");
    find(x.omp_set_num_threads, "omp_set_num_threads");
    find(x.omp_set_dynamic, "omp_set_dynamic");
    find(x.omp_get_max_threads, "omp_get_max_threads");
    find(x.omp_get_dynamic, "omp_get_dynamic");
    ThreadRuntimes& r = x.runtimes;
    r.blas_pool = x.openblas_set_num_threads && x.openblas_get_num_threads;
    if (r.blas_pool) {
      const int parallel = x.openblas_get_parallel ? x.openblas_get_parallel() : -1;
      r.blas = std::string(x.openblas_get_config ? x.openblas_get_config() : "OpenBLAS") +
               (parallel == 2   ? " (OpenMP build: shares the OpenMP pool)"
                : parallel == 1 ? " (pthread build)"
                                : "");
    } else {
      void* dgemm = dlsym(RTLD_DEFAULT, "dgemm_");
      r.blas = "no thread pool (" + (dgemm ? library_of(dgemm) : std::string("no BLAS loaded")) +
               ", e.g. the reference BLAS: runs on the calling thread)";
    }
    r.openmp_pool = x.omp_set_num_threads && x.omp_set_dynamic && x.omp_get_max_threads;
    r.openmp = r.openmp_pool ? library_of(reinterpret_cast<void*>(x.omp_set_num_threads))
                             : std::string("none loaded");
    return x;
  }();
  return e;
}

struct State {
  std::mutex mutex;
  bool configured = false;
  UsableCores cores;
  ThreadPlan plan;
  int blas_applied = 0, openmp_applied = 0;  // 0: not applied yet
  bool decision_logged = false;              // the first factorization's count is always logged
  // auto: other work on the mask's CPUs, measured from one factorization to the next.
  std::optional<OtherCpuUse> other_use;
  std::optional<double> others;  // the last measurement (cores); none yet: assume busy
};

State& state() {
  static State s;
  return s;
}

// Callers hold the state's mutex.
void ensure_configured(State& s) {
  if (s.configured) return;
  s.cores = usable_cores();
  s.plan = plan_threads({}, process_environment(), s.cores.count);
  s.other_use.emplace(s.cores.cpus);
  s.configured = true;
}

void apply(State& s, int blas, int openmp) {
  const Entry& e = entry();
  if (blas == s.blas_applied && openmp == s.openmp_applied) return;
  if (e.runtimes.openmp_pool) {
    e.omp_set_dynamic(1);
    e.omp_set_num_threads(openmp);
  }
  // Last: an OpenMP build of OpenBLAS sets the OpenMP count to its own here.
  if (e.runtimes.blas_pool) e.openblas_set_num_threads(blas);
  s.blas_applied = blas;
  s.openmp_applied = openmp;
}

}  // namespace

const ThreadRuntimes& thread_runtimes() {
  return entry().runtimes;
}

const ThreadPlan& configure_threads(const ThreadRequest& request) {
  State& s = state();
  std::lock_guard lock(s.mutex);
  s.cores = usable_cores();
  s.plan = plan_threads(request, process_environment(), s.cores.count);
  s.configured = true;
  s.blas_applied = s.openmp_applied = 0;
  s.decision_logged = false;
  s.other_use.emplace(s.cores.cpus);
  s.others.reset();
  apply(s, s.plan.by_size ? 1 : s.plan.blas, s.plan.openmp);
  return s.plan;
}

const ThreadPlan& thread_plan() {
  State& s = state();
  std::lock_guard lock(s.mutex);
  ensure_configured(s);
  return s.plan;
}

const UsableCores& thread_cores() {
  State& s = state();
  std::lock_guard lock(s.mutex);
  ensure_configured(s);
  return s.cores;
}

int set_threads_for_factorization(double flops, const char* solver) {
  State& s = state();
  std::lock_guard lock(s.mutex);
  ensure_configured(s);
  if (s.plan.by_size && s.plan.blas > 1)
    if (auto o = s.other_use->since_last()) s.others = o;
  // Until other work has been measured, the CPUs count as taken: one thread.
  const double mask = static_cast<double>(s.cores.cpus.size());
  const double free_cpus = s.others ? mask - *s.others : 1.0;
  const int blas = s.plan.threads_for(flops, free_cpus);
  const int before = s.blas_applied;
  apply(s, blas, s.plan.openmp);
  if (before != blas || !s.decision_logged) {
    s.decision_logged = true;
    std::ostringstream why;
    if (s.plan.by_size) {
      why << "auto: " << (flops >= kAutoParallelFlops ? "at or above " : "below ")
          << kAutoParallelFlops << " flops";
      if (flops >= kAutoParallelFlops && s.plan.blas > 1) {
        if (s.others)
          why << "; other work used " << std::round(10 * *s.others) / 10 << " of " << mask
              << " CPUs since the last factorization";
        else
          why << "; other work not measured yet";
      }
    } else {
      why << s.plan.source;
    }
    logger("fsci.threads")
        ->info("{} factorization of {:.3g} flops: {} BLAS thread{}, OpenMP {} ({})", solver, flops,
               blas, blas == 1 ? "" : "s", s.plan.openmp, why.str());
  }
  return blas;
}

int blas_threads_in_effect() {
  const Entry& e = entry();
  return e.runtimes.blas_pool ? e.openblas_get_num_threads() : -1;
}

int openmp_threads_in_effect() {
  const Entry& e = entry();
  return e.runtimes.openmp_pool ? e.omp_get_max_threads() : -1;
}

bool openmp_dynamic_in_effect() {
  const Entry& e = entry();
  return e.runtimes.openmp_pool && e.omp_get_dynamic && e.omp_get_dynamic() != 0;
}

}  // namespace fsci::core

#include "core/la/ThreadPlan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace fsci::core {

namespace {

// A positive thread count from an environment value: "4", or OMP_NUM_THREADS's nested form
// "4,2" (the outer level counts here). Anything else is reported and ignored.
std::optional<int> env_count(const EnvLookup& env, const char* name, ThreadPlan& plan) {
  const std::optional<std::string> v = env(name);
  if (!v || v->empty()) return std::nullopt;
  const std::string first = v->substr(0, v->find(','));
  int n = 0;
  bool digits = !first.empty() && first.size() <= 6;
  for (char c : first) digits = digits && c >= '0' && c <= '9';
  if (digits) n = std::stoi(first);
  if (!digits || n < 1) {
    plan.notes.push_back(std::string(name) + "='" + *v + "' is not a thread count >= 1; ignored");
    return std::nullopt;
  }
  return n;
}

std::string setting(const char* name, int n) {
  return std::string(name) + "=" + std::to_string(n);
}

}  // namespace

int ThreadPlan::threads_for(double flops, double free_cpus) const {
  if (!by_size) return blas;
  if (flops < kAutoParallelFlops) return 1;
  const double free_rounded = std::floor(std::min(free_cpus, 1e6) + 0.2);
  return std::clamp(static_cast<int>(free_rounded), 1, blas);
}

std::string ThreadPlan::describe() const {
  std::ostringstream s;
  if (by_size && blas > 1) {
    s << "1 thread for factorizations below " << kAutoParallelFlops << " flops, up to " << blas
      << " at or above (as many as other work leaves free); OpenMP " << openmp;
  } else {
    s << blas << " BLAS thread" << (blas == 1 ? "" : "s") << ", OpenMP " << openmp;
  }
  return s.str();
}

EnvLookup process_environment() {
  return [](const char* name) -> std::optional<std::string> {
    const char* v = std::getenv(name);
    if (!v) return std::nullopt;
    return std::string(v);
  };
}

ThreadPlan plan_threads(const ThreadRequest& request, const EnvLookup& env, int cores) {
  ThreadPlan plan;
  plan.cores = std::max(1, cores);
  const std::optional<int> blas_env = env_count(env, "OPENBLAS_NUM_THREADS", plan);
  const std::optional<int> omp_env = env_count(env, "OMP_NUM_THREADS", plan);

  if (request.threads > 0) {
    plan.by_size = false;
    plan.source = "solver.threads = " + std::to_string(request.threads) +
                  (request.origin.empty() ? "" : " (" + request.origin + ")");
    plan.blas = std::min(request.threads, plan.cores);
    if (request.threads > plan.cores)
      plan.notes.push_back("solver.threads = " + std::to_string(request.threads) +
                           " capped at the " + std::to_string(plan.cores) + " usable cores");
    if (blas_env)
      plan.notes.push_back(setting("OPENBLAS_NUM_THREADS", *blas_env) +
                           " in the environment is overridden by solver.threads");
    if (omp_env)
      plan.notes.push_back(setting("OMP_NUM_THREADS", *omp_env) +
                           " in the environment is overridden by solver.threads");
    return plan;
  }

  if (blas_env || omp_env) {
    plan.by_size = false;
    const int blas = blas_env ? *blas_env : *omp_env;
    plan.source = "environment: " + (blas_env ? setting("OPENBLAS_NUM_THREADS", *blas_env) : "") +
                  (blas_env && omp_env ? ", " : "") +
                  (omp_env ? setting("OMP_NUM_THREADS", *omp_env) : "");
    plan.blas = std::min(blas, plan.cores);
    if (blas > plan.cores)
      plan.notes.push_back("BLAS threads " + std::to_string(blas) + " capped at the " +
                           std::to_string(plan.cores) + " usable cores");
    const int omp = omp_env ? *omp_env : 1;
    plan.openmp = std::max(1, std::min(omp, plan.cores / plan.blas));
    if (plan.openmp < omp)
      plan.notes.push_back("OpenMP threads " + std::to_string(omp) + " capped at " +
                           std::to_string(plan.openmp) + " (BLAS " + std::to_string(plan.blas) +
                           " x OpenMP <= " + std::to_string(plan.cores) + " usable cores)");
    return plan;
  }

  plan.by_size = true;
  plan.source = request.origin.empty() ? "auto (the default)"
                                       : "solver.threads = auto (" + request.origin + ")";
  plan.blas = plan.cores;
  plan.openmp = 1;
  return plan;
}

}  // namespace fsci::core

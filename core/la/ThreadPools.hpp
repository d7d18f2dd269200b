#pragma once
// The thread pools of the libraries behind the direct solvers, set together from one ThreadPlan
// (ThreadPlan.hpp says how it is decided):
//   * the BLAS pool: OpenBLAS's, found at run time (dlsym of openblas_set_num_threads), so a
//     reference BLAS installed by Debian's alternatives instead is handled too — it has no pool
//     and runs on the calling thread;
//   * the OpenMP runtime's, in which CHOLMOD opens its parallel regions. Debian's CHOLMOD asks
//     for 4 threads in a num_threads clause, which omp_set_num_threads alone does not bound;
//     with dynamic adjustment on, libgomp caps every team at nthreads-var (and lowers it by the
//     load average), so omp_set_dynamic(1) + omp_set_num_threads(n) does.
// The OpenMP settings are those of the calling thread's task: call from the thread that runs the
// solvers (fsci runs them on the main thread).
//
// Calling order: configure_threads(request) once at start-up (the fsci app does; without it
// the plan is `auto`); the direct solvers call set_threads_for_factorization(flops, name) before
// each numeric factorization; the rest reads back what is in effect (tests, the run log).
#include <string>

#include "core/la/ThreadPlan.hpp"
#include "core/util/UsableCores.hpp"

namespace fsci::core {

struct ThreadRuntimes {
  bool blas_pool = false;    // a BLAS whose thread count fsci controls (OpenBLAS)
  std::string blas;          // "OpenBLAS 0.3.21 ... (pthread)" / "no thread pool (reference ...)"
  bool openmp_pool = false;  // an OpenMP runtime is loaded (CHOLMOD's)
  std::string openmp;        // "libgomp.so.1" / "none loaded"
};
const ThreadRuntimes& thread_runtimes();

// Resolves the request against the process environment and the usable cores, applies the
// counts a fixed plan names (an `auto` plan starts at one thread), and keeps the plan for the
// solvers. Returns it; thread_plan() returns it later (auto until configured).
const ThreadPlan& configure_threads(const ThreadRequest& request);
const ThreadPlan& thread_plan();
const UsableCores& thread_cores();  // what the plan was made for

// Sets the pools for a factorization predicted to need `flops` (0 for one without BLAS-3 work,
// e.g. CHOLMOD's simplicial path) and returns the BLAS threads in effect. Under `auto`, a large
// factorization gets the CPUs other work left free since the previous call (OtherCpuUse.hpp;
// one thread until that has been measured over at least 0.2 s). Logs a line (logger
// "fsci.threads") at the first call and when the count changes, naming `solver` and the flops.
int set_threads_for_factorization(double flops, const char* solver);

// Read back from the libraries: -1 where there is no such pool.
int blas_threads_in_effect();
int openmp_threads_in_effect();  // omp_get_max_threads()
bool openmp_dynamic_in_effect();

}  // namespace fsci::core

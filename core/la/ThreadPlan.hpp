#pragma once
// How many threads the direct solvers' libraries may use: one decision for the BLAS pool
// (OpenBLAS) and the OpenMP runtime (CHOLMOD's parallel regions) together, from the config's
// `solver.threads: auto | N`, the environment and the cores the process may use.
//
//   solver.threads: N    N BLAS threads, capped at the usable cores; OpenMP 1.
//   auto, with OPENBLAS_NUM_THREADS or OMP_NUM_THREADS set: those counts (the BLAS takes
//                        OMP_NUM_THREADS when OPENBLAS_NUM_THREADS is unset, as OpenBLAS itself
//                        does), capped so that BLAS x OpenMP <= usable cores.
//   auto, neither set:   per factorization, by the flop count its symbolic analysis predicts:
//                        one thread below kAutoParallelFlops; at or above it the usable cores
//                        that other work leaves free (measured since the last factorization,
//                        OtherCpuUse.hpp), at least one; OpenMP 1.
// BLAS x OpenMP never exceeds the usable cores, and with more than one BLAS thread OpenMP is 1,
// so no threaded BLAS runs inside an OpenMP region.
//
// Why one thread below the threshold: the factorizations of 2D meshes and small 3D ones are
// many small dense blocks; two pools as large as the machine (OpenBLAS's, whose idle threads
// spin in sched_yield for ~0.1 s after every call, and OpenMP's) then wait for each other on
// cores that other work keeps busy. Measured: DFG 2D-1 under two memory-touching processes
// 14-28 s with the library defaults against 2.6-3.1 s with one BLAS thread; idle, within 15 %
// (bench/results/threads.md has the table and the threshold's measurement).
//
// Why not all cores when other work runs: a fork-join BLAS splits every call evenly; when one
// of its threads waits for a core, the whole call waits. The 3D cantilever at 50k DOFs under
// the compiles of other users: 96 s on one thread, 205 s on two.
//
// Calling order: plan = plan_threads(request, env, cores); then plan.threads_for(flops,
// free_cpus) per factorization. Pure: it reads neither the environment nor the machine
// (ThreadPools.hpp does).
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fsci::core {

// Factorizations predicted to need at least this many flops run on more than one thread under
// `auto`, and only on CPUs other work leaves free. Flops per factorization: DFG 2D-1 (quad9, 22k
// DOFs, UMFPACK) 1.8e9; the 3D cantilever (hex8, CHOLMOD) 3.0e7 at 2.5k DOFs, 2.2e9 at 16k,
// 1.6e10 at 50k, 8.5e10 at 112k. On this project's 2-core machine two threads were slower than
// one at every one of these sizes, by 2.4x at 16k and 1.2-1.3x at 50k and 112k, even with the
// other users' work at low priority (bench/results/threads-threshold.md); the threshold sits
// above them. An idle machine may gain below it: measure there before lowering it.
inline constexpr double kAutoParallelFlops = 1e11;

struct ThreadRequest {
  int threads = 0;     // 0: auto
  std::string origin;  // where the value was given ("scene.yaml:41:12", "--set solver.threads=1")
};

struct ThreadPlan {
  int cores = 1;        // usable cores
  bool by_size = true;  // auto without environment: decided per factorization
  int blas = 1;         // BLAS threads; with by_size the count for large factorizations
  int openmp = 1;       // OpenMP threads (an upper bound: libgomp may use fewer, see pools)
  std::string source;   // where the decision came from, for the run log
  std::vector<std::string> notes;  // caps applied and settings overridden, for the run log
  // BLAS threads for a factorization predicted to need `flops` (0: no BLAS-3 work). With
  // by_size, at most the CPUs of the mask other work leaves free, `free_cpus`, a CPU counting
  // when at least 0.8 of it is free (a fixed plan is the user's choice and ignores it).
  int threads_for(double flops, double free_cpus = 1e9) const;
  // "1 thread for factorizations below 1e+11 flops, up to 2 at or above (...)" or
  // "2 BLAS threads, OpenMP 1"
  std::string describe() const;
};

// Looks up an environment variable (std::getenv in the application, a map in tests).
using EnvLookup = std::function<std::optional<std::string>(const char* name)>;
EnvLookup process_environment();

ThreadPlan plan_threads(const ThreadRequest& request, const EnvLookup& env, int cores);

}  // namespace fsci::core

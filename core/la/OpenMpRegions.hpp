#pragma once
// CHOLMOD's OpenMP parallel regions run on the calling thread when fsci's thread plan gives
// OpenMP one thread.
//
// Debian's CHOLMOD opens an OpenMP region (GOMP_parallel with num_threads(4) and an if-clause on
// the front's size) several times per supernode: about 2,600 per numeric factorization of the
// 3D cantilever at 16k DOFs. Even a team of one costs libgomp three system calls per region: the
// futex wake of the team's closing barrier and, with dynamic adjustment on (ThreadPools.hpp caps
// the hard-coded 4 that way), sched_getaffinity and sysinfo for the load average. Over the 24
// factorizations of that run: 200k futex, 63k sched_getaffinity and 63k sysinfo calls, the
// largest part of its system time (bench/results/structure-3d-step-profile.md).
//
// fsci therefore defines GOMP_parallel, libgomp's entry point for `#pragma omp parallel`: inside
// an InlineOpenMpRegions scope on this thread it calls the region's body once on the calling
// thread, which is what a team of one does (outside a team omp_get_num_threads() is 1 and
// omp_get_thread_num() is 0, and these two are all CHOLMOD's regions ask: they are static
// `parallel for` loops); outside such a scope, and on every other thread, it forwards to
// libgomp's. Interposing works because the executable's definition comes first in the dynamic
// linker's lookup; inlined_openmp_regions() counts the regions it ran, so a test can check it.
//
// Calling order: construct InlineOpenMpRegions(on) around the library call (CholmodSolver does,
// with on = the plan's OpenMP count is 1); it nests, and restores the previous state when it goes.
namespace fsci::core {

class InlineOpenMpRegions {
 public:
  explicit InlineOpenMpRegions(bool on);
  ~InlineOpenMpRegions();
  InlineOpenMpRegions(const InlineOpenMpRegions&) = delete;
  InlineOpenMpRegions& operator=(const InlineOpenMpRegions&) = delete;

 private:
  bool on_;
};

// Regions run inline since the start of the process (all threads).
long inlined_openmp_regions();

}  // namespace fsci::core

// The pools as the libraries report them after configure_threads (ThreadPools.hpp): OpenBLAS's
// thread count and the OpenMP runtime's, for an explicit setting, for `auto` by factorization
// size, with the environment set, and on a process bound to one CPU; and CHOLMOD's hard-coded
// OpenMP regions bounded by the cap (threads counted in /proc/self/task).
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <sched.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "core/la/CholmodSolver.hpp"
#include "core/la/OpenMpRegions.hpp"
#include "core/la/ThreadPools.hpp"

namespace fsci::core {
namespace {

// Sets (or unsets) an environment variable for one test and restores it.
class EnvGuard {
 public:
  EnvGuard(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      setenv(name, value, 1);
    else
      unsetenv(name);
  }
  ~EnvGuard() {
    if (old_)
      setenv(name_, old_->c_str(), 1);
    else
      unsetenv(name_);
  }
  EnvGuard(const EnvGuard&) = delete;
  EnvGuard& operator=(const EnvGuard&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

int tasks_of_this_process() {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/task")) ++n;
  return n;
}

// 7-point Laplacian on an m^3 grid: its nested-dissection fronts make CHOLMOD go supernodal.
void laplacian_3d(SparseMatrix& A, int m) {
  const int n = m * m * m;
  auto id = [m](int i, int j, int k) { return i + m * (j + m * k); };
  SparsityBuilder b(n);
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const int p = id(i, j, k);
        b.add_entry(p, p);
        if (i + 1 < m) b.add_entry(id(i + 1, j, k), p);
        if (j + 1 < m) b.add_entry(id(i, j + 1, k), p);
        if (k + 1 < m) b.add_entry(id(i, j, k + 1), p);
      }
  b.build(A);
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const int p = id(i, j, k);
        A.add_entry(p, p, 6.0);
        if (i + 1 < m) A.add_entry(id(i + 1, j, k), p, -1.0);
        if (j + 1 < m) A.add_entry(id(i, j + 1, k), p, -1.0);
        if (k + 1 < m) A.add_entry(id(i, j, k + 1), p, -1.0);
      }
  A.set_symmetric(true);
}

TEST(ThreadPools, RuntimesAreFoundOrReportedAbsent) {
  const ThreadRuntimes& rt = thread_runtimes();
  EXPECT_FALSE(rt.blas.empty());
  EXPECT_FALSE(rt.openmp.empty());
  if (!rt.blas_pool) {
    EXPECT_NE(rt.blas.find("no thread pool"), std::string::npos);
  }
  EXPECT_EQ(blas_threads_in_effect() == -1, !rt.blas_pool);
  EXPECT_EQ(openmp_threads_in_effect() == -1, !rt.openmp_pool);
}

TEST(ThreadPools, OneThreadSetsBothPools) {
  const ThreadPlan& p = configure_threads({1, "test"});
  EXPECT_EQ(p.blas, 1);
  if (thread_runtimes().blas_pool) {
    EXPECT_EQ(blas_threads_in_effect(), 1);
  }
  if (thread_runtimes().openmp_pool) {
    EXPECT_EQ(openmp_threads_in_effect(), 1);
    EXPECT_TRUE(openmp_dynamic_in_effect());  // what bounds CHOLMOD's num_threads(4)
  }
}

TEST(ThreadPools, TwoThreadsGoToTheBlasAndOpenmpKeepsOne) {
  if (usable_cores().count < 2) GTEST_SKIP() << "one usable core";
  configure_threads({2, "test"});
  if (thread_runtimes().blas_pool) {
    EXPECT_EQ(blas_threads_in_effect(), 2);
  }
  if (thread_runtimes().openmp_pool) {
    EXPECT_EQ(openmp_threads_in_effect(), 1);
  }
}

TEST(ThreadPools, AutoDecidesPerFactorizationBySize) {
  EnvGuard b("OPENBLAS_NUM_THREADS", nullptr), o("OMP_NUM_THREADS", nullptr);
  const ThreadPlan& p = configure_threads({});
  ASSERT_TRUE(p.by_size);
  const int cores = thread_cores().count;
  const bool pool = thread_runtimes().blas_pool;
  if (pool) {
    EXPECT_EQ(blas_threads_in_effect(), 1);  // auto starts on one thread
  }
  SparseMatrix A;
  laplacian_3d(A, 12);  // 1728 equations: far below the threshold
  CholmodSolver s;
  s.factorize(A);
  if (pool) {
    EXPECT_EQ(blas_threads_in_effect(), 1);
  }
  // Large: all cores that other work leaves free (measured since the last factorization, so
  // on a busy machine one), never more than the usable cores.
  const int large = set_threads_for_factorization(10 * kAutoParallelFlops, "test");
  EXPECT_GE(large, 1);
  EXPECT_LE(large, cores);
  if (pool) {
    EXPECT_EQ(blas_threads_in_effect(), large);
  }
  if (thread_runtimes().openmp_pool) {
    EXPECT_EQ(openmp_threads_in_effect(), 1);
  }
  EXPECT_EQ(set_threads_for_factorization(1e6, "test"), 1);
  if (pool) {
    EXPECT_EQ(blas_threads_in_effect(), 1);
  }
}

TEST(ThreadPools, EnvironmentIsRespectedUnderAuto) {
  if (usable_cores().count < 2) GTEST_SKIP() << "one usable core";
  EnvGuard b("OPENBLAS_NUM_THREADS", "1"), o("OMP_NUM_THREADS", "2");
  const ThreadPlan& p = configure_threads({});
  EXPECT_FALSE(p.by_size);
  EXPECT_EQ(p.source, "environment: OPENBLAS_NUM_THREADS=1, OMP_NUM_THREADS=2");
  EXPECT_EQ(set_threads_for_factorization(10 * kAutoParallelFlops, "test"), 1);
  if (thread_runtimes().blas_pool) {
    EXPECT_EQ(blas_threads_in_effect(), 1);
  }
  if (thread_runtimes().openmp_pool) {
    EXPECT_EQ(openmp_threads_in_effect(), 2);
  }
}

TEST(ThreadPools, ProcessBoundToOneCpuRunsOneThread) {
  cpu_set_t old_mask;
  ASSERT_EQ(sched_getaffinity(0, sizeof(old_mask), &old_mask), 0);
  if (CPU_COUNT(&old_mask) < 2) GTEST_SKIP() << "already one CPU";
  int first = 0;
  while (!CPU_ISSET(first, &old_mask)) ++first;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(first, &one);
  ASSERT_EQ(sched_setaffinity(0, sizeof(one), &one), 0);
  EnvGuard b("OPENBLAS_NUM_THREADS", nullptr), o("OMP_NUM_THREADS", nullptr);
  const ThreadPlan& p = configure_threads({4, "test"});
  const int large = set_threads_for_factorization(10 * kAutoParallelFlops, "test");
  const int cores = thread_cores().count;
  sched_setaffinity(0, sizeof(old_mask), &old_mask);
  EXPECT_EQ(cores, 1);
  EXPECT_EQ(p.blas, 1);
  EXPECT_EQ(large, 1);
  EXPECT_FALSE(p.notes.empty());  // "solver.threads = 4 capped at the 1 usable cores"
}

TEST(ThreadPools, CholmodOpenmpRegionsStayOnTheCallingThread) {
  if (!thread_runtimes().openmp_pool) GTEST_SKIP() << "no OpenMP runtime loaded";
  configure_threads({1, "test"});
  SparseMatrix A;
  laplacian_3d(A, 24);  // 13824 equations, supernodal
  const int before = tasks_of_this_process();
  const long regions = inlined_openmp_regions();
  {
    CholmodSolver s;
    s.factorize(A);
  }
  EXPECT_EQ(tasks_of_this_process(), before) << "CHOLMOD started OpenMP threads despite the cap";
  // The regions were opened and ran on this thread (openmp_regions_test.cpp is the control:
  // outside that scope the same entry point starts a team).
  EXPECT_GT(inlined_openmp_regions(), regions);
}

}  // namespace
}  // namespace fsci::core

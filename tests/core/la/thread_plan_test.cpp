// The thread decision (ThreadPlan.hpp) from solver.threads, the environment and the usable
// cores: auto's choice by factorization size, the environment respected when set, explicit
// settings winning over it, and BLAS x OpenMP never above the cores.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "core/la/ThreadPlan.hpp"

namespace fsci::core {
namespace {

EnvLookup env_of(std::map<std::string, std::string> vars) {
  return [vars](const char* name) -> std::optional<std::string> {
    auto it = vars.find(name);
    if (it == vars.end()) return std::nullopt;
    return it->second;
  };
}

bool mentions(const ThreadPlan& p, const std::string& text) {
  for (const auto& n : p.notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

TEST(ThreadPlan, AutoUsesOneThreadForSmallFactorizationsAndAllCoresForLargeOnes) {
  const ThreadPlan p = plan_threads({}, env_of({}), 2);
  EXPECT_TRUE(p.by_size);
  EXPECT_EQ(p.openmp, 1);
  EXPECT_EQ(p.threads_for(0.0), 1);    // simplicial: no BLAS-3 work
  EXPECT_EQ(p.threads_for(1.8e9), 1);  // DFG 2D-1, UMFPACK
  EXPECT_EQ(p.threads_for(0.99 * kAutoParallelFlops), 1);
  EXPECT_EQ(p.threads_for(kAutoParallelFlops), 2);
  EXPECT_EQ(p.threads_for(8.5e10), 1);  // 3D cantilever, 112k DOFs
  EXPECT_NE(p.source.find("auto"), std::string::npos);
  EXPECT_TRUE(p.notes.empty());
  // Eight usable cores: large factorizations take all eight, OpenMP still one.
  const ThreadPlan p8 = plan_threads({}, env_of({}), 8);
  EXPECT_EQ(p8.threads_for(1e12), 8);
  EXPECT_EQ(p8.openmp, 1);
  // One usable core: one thread whatever the size.
  EXPECT_EQ(plan_threads({}, env_of({}), 1).threads_for(1e12), 1);
}

TEST(ThreadPlan, AutoLeavesTheCoresOtherWorkUses) {
  const ThreadPlan p = plan_threads({}, env_of({}), 2);
  const double large = 10 * kAutoParallelFlops;
  EXPECT_EQ(p.threads_for(large, 2.0), 2);   // idle
  EXPECT_EQ(p.threads_for(large, 1.85), 2);  // a little other work
  EXPECT_EQ(p.threads_for(large, 1.7), 1);   // 0.3 of a core taken: it would stall the calls
  EXPECT_EQ(p.threads_for(large, 0.0), 1);   // two CPU loops: never below one
  EXPECT_EQ(p.threads_for(1e6, 2.0), 1);     // small stays on one thread
  const ThreadPlan p8 = plan_threads({}, env_of({}), 8);
  EXPECT_EQ(p8.threads_for(large, 5.2), 5);
  EXPECT_EQ(p8.threads_for(large, 4.7), 4);
  EXPECT_EQ(p8.threads_for(large, 64.0), 8);  // a 64-CPU mask under an 8-core quota
  // A fixed plan is the user's choice: other work does not change it.
  EXPECT_EQ(plan_threads({2, "x"}, env_of({}), 2).threads_for(large, 0.0), 2);
  EXPECT_EQ(plan_threads({}, env_of({{"OPENBLAS_NUM_THREADS", "2"}}), 2).threads_for(large, 0.0),
            2);
}

TEST(ThreadPlan, ExplicitSettingIsCappedAtTheUsableCores) {
  const ThreadPlan p = plan_threads({2, "scene.yaml:40:12"}, env_of({}), 2);
  EXPECT_FALSE(p.by_size);
  EXPECT_EQ(p.blas, 2);
  EXPECT_EQ(p.openmp, 1);
  EXPECT_EQ(p.threads_for(1.0), 2);  // fixed: not by size
  EXPECT_EQ(p.source, "solver.threads = 2 (scene.yaml:40:12)");
  const ThreadPlan capped = plan_threads({8, "x"}, env_of({}), 2);
  EXPECT_EQ(capped.blas, 2);
  EXPECT_TRUE(mentions(capped, "capped at the 2 usable cores"));
}

TEST(ThreadPlan, ExplicitSettingOverridesTheEnvironmentAndSaysSo) {
  const ThreadPlan p =
      plan_threads({1, "--set solver.threads=1"},
                   env_of({{"OPENBLAS_NUM_THREADS", "2"}, {"OMP_NUM_THREADS", "2"}}), 2);
  EXPECT_EQ(p.blas, 1);
  EXPECT_EQ(p.openmp, 1);
  EXPECT_TRUE(mentions(p, "OPENBLAS_NUM_THREADS=2 in the environment is overridden"));
  EXPECT_TRUE(mentions(p, "OMP_NUM_THREADS=2 in the environment is overridden"));
}

TEST(ThreadPlan, AutoRespectsOpenblasNumThreads) {
  const ThreadPlan p = plan_threads({}, env_of({{"OPENBLAS_NUM_THREADS", "1"}}), 2);
  EXPECT_FALSE(p.by_size);
  EXPECT_EQ(p.blas, 1);
  EXPECT_EQ(p.openmp, 1);
  EXPECT_EQ(p.threads_for(1e12), 1);
  EXPECT_EQ(p.source, "environment: OPENBLAS_NUM_THREADS=1");
  // Two BLAS threads asked for: used also for small factorizations (the user's choice).
  const ThreadPlan two = plan_threads({}, env_of({{"OPENBLAS_NUM_THREADS", "2"}}), 2);
  EXPECT_EQ(two.threads_for(1.0), 2);
}

TEST(ThreadPlan, OmpNumThreadsAloneSetsTheBlasAsOpenblasDoesAndOpenmpIsCapped) {
  const ThreadPlan p = plan_threads({}, env_of({{"OMP_NUM_THREADS", "2"}}), 2);
  EXPECT_EQ(p.blas, 2);
  EXPECT_EQ(p.openmp, 1);  // 2 x 2 would be 4 threads on 2 cores
  EXPECT_TRUE(mentions(p, "OpenMP threads 2 capped at 1"));
  const ThreadPlan one = plan_threads({}, env_of({{"OMP_NUM_THREADS", "1"}}), 2);
  EXPECT_EQ(one.blas, 1);
  EXPECT_EQ(one.openmp, 1);
}

TEST(ThreadPlan, OneBlasThreadLeavesTheCoresToOpenmp) {
  const ThreadPlan p =
      plan_threads({}, env_of({{"OPENBLAS_NUM_THREADS", "1"}, {"OMP_NUM_THREADS", "2"}}), 2);
  EXPECT_EQ(p.blas, 1);
  EXPECT_EQ(p.openmp, 2);
  EXPECT_TRUE(p.notes.empty());
  EXPECT_EQ(p.source, "environment: OPENBLAS_NUM_THREADS=1, OMP_NUM_THREADS=2");
}

TEST(ThreadPlan, NestedOmpListAndBadValues) {
  const ThreadPlan nested = plan_threads({}, env_of({{"OMP_NUM_THREADS", "4,2"}}), 4);
  EXPECT_EQ(nested.blas, 4);
  EXPECT_EQ(nested.openmp, 1);
  const ThreadPlan bad = plan_threads({}, env_of({{"OPENBLAS_NUM_THREADS", "two"}}), 2);
  EXPECT_TRUE(bad.by_size);  // ignored: back to auto
  EXPECT_TRUE(mentions(bad, "OPENBLAS_NUM_THREADS='two' is not a thread count"));
  const ThreadPlan zero = plan_threads({}, env_of({{"OMP_NUM_THREADS", "0"}}), 2);
  EXPECT_TRUE(zero.by_size);
  EXPECT_TRUE(mentions(zero, "OMP_NUM_THREADS='0'"));
}

TEST(ThreadPlan, BlasTimesOpenmpNeverExceedsTheCores) {
  for (int cores = 1; cores <= 8; ++cores)
    for (int b = 0; b <= 9; ++b)
      for (int o = 0; o <= 9; ++o)
        for (int req = 0; req <= 9; ++req) {
          std::map<std::string, std::string> vars;
          if (b) vars["OPENBLAS_NUM_THREADS"] = std::to_string(b);
          if (o) vars["OMP_NUM_THREADS"] = std::to_string(o);
          const ThreadPlan p = plan_threads({req, ""}, env_of(vars), cores);
          const int blas = p.threads_for(1e15);
          ASSERT_GE(blas, 1);
          ASSERT_GE(p.openmp, 1);
          ASSERT_LE(blas * p.openmp, cores)
              << "cores " << cores << " env " << b << "," << o << " request " << req;
        }
}

}  // namespace
}  // namespace fsci::core

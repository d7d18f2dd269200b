// fsci's GOMP_parallel (core/la/OpenMpRegions.hpp): inside an InlineOpenMpRegions scope a
// parallel region runs once on the calling thread; outside it, libgomp runs it with a team.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "core/la/OpenMpRegions.hpp"
#include "core/la/ThreadPools.hpp"

extern "C" void GOMP_parallel(void (*fn)(void*), void* data, unsigned num_threads, unsigned flags);

namespace fsci::core {
namespace {

void count_call(void* data) {
  static_cast<std::atomic<int>*>(data)->fetch_add(1);
}

TEST(OpenMpRegions, InsideTheScopeARegionRunsOnceOnTheCallingThread) {
  std::atomic<int> calls{0};
  const long before = inlined_openmp_regions();
  {
    const InlineOpenMpRegions scope(true);
    { const InlineOpenMpRegions nested(true); }
    GOMP_parallel(count_call, &calls, 4, 0);  // still inside the outer scope
  }
  EXPECT_EQ(calls.load(), 1);
  EXPECT_EQ(inlined_openmp_regions(), before + 1);
  // A scope constructed with `false` changes nothing; another thread has its own state.
  {
    const InlineOpenMpRegions scope(true);
    std::thread other([&] {
      const InlineOpenMpRegions off(false);
      EXPECT_EQ(inlined_openmp_regions(), before + 1);
    });
    other.join();
  }
}

// The control: outside a scope the region goes to libgomp, which starts a team of four.
TEST(OpenMpRegions, OutsideTheScopeLibgompRunsTheTeam) {
  auto set_dynamic = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_dynamic"));
  auto set_levels =
      reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"));
  if (!set_dynamic || !dlsym(RTLD_NEXT, "GOMP_parallel")) GTEST_SKIP() << "no libgomp loaded";
  set_dynamic(0);
  if (set_levels) set_levels(1);
  std::atomic<int> calls{0};
  const long before = inlined_openmp_regions();
  GOMP_parallel(count_call, &calls, 4, 0);
  EXPECT_EQ(calls.load(), 4);
  EXPECT_EQ(inlined_openmp_regions(), before);
  configure_threads({1, "test"});  // the plan's settings back for what runs next
}

}  // namespace
}  // namespace fsci::core

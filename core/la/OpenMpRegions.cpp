#include "core/la/OpenMpRegions.hpp"

#include <dlfcn.h>

#include <atomic>

namespace fsci::core {

namespace {

thread_local int inline_depth = 0;
std::atomic<long> inlined{0};

}  // namespace

InlineOpenMpRegions::InlineOpenMpRegions(bool on) : on_(on) {
  if (on_) ++inline_depth;
}

InlineOpenMpRegions::~InlineOpenMpRegions() {
  if (on_) --inline_depth;
}

long inlined_openmp_regions() {
  return inlined.load(std::memory_order_relaxed);
}

}  // namespace fsci::core

// libgomp's ABI (GOMP_4.0): `#pragma omp parallel` compiles to GOMP_parallel(body, data,
// num_threads, flags); the body takes the shared data and runs once per team member.
extern "C" void GOMP_parallel(void (*fn)(void*), void* data, unsigned num_threads, unsigned flags) {
  using Real = void (*)(void (*)(void*), void*, unsigned, unsigned);
  if (fsci::core::inline_depth > 0) {
    fsci::core::inlined.fetch_add(1, std::memory_order_relaxed);
    fn(data);
    return;
  }
  static const Real real = reinterpret_cast<Real>(dlsym(RTLD_NEXT, "GOMP_parallel"));
  if (!real) {  // no OpenMP runtime loaded: a team of one
    fn(data);
    return;
  }
  real(fn, data, num_threads, flags);
}

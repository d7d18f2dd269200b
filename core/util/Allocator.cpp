#include "core/util/Allocator.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace fsci::core {

void keep_freed_memory_mapped() {
#if defined(__GLIBC__)
  // 1 GiB: blocks below this come from the heap (brk), which is never unmapped while the
  // trim threshold is not reached; the heap can still grow to any size.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
#endif
}

}  // namespace fsci::core

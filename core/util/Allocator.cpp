#include "core/util/Allocator.hpp"

#include <cstdlib>  // brings in <features.h>, which defines __GLIBC__ for the test below

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace fsci::core {

void keep_freed_memory_mapped() {
#if defined(__GLIBC__)
  // No mmap'ed blocks at all (the mmap threshold caps at 32 MiB, and bigger solver workspaces
  // matter most): everything comes from the heap, which is trimmed back to the kernel only
  // when more than 1 GiB sits free at its top.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 16 << 20);
#endif
}

}  // namespace fsci::core

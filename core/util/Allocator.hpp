#pragma once
// Keep freed memory mapped. On this class of machine the first touch of fresh memory costs
// ~12 µs per 4 KiB page, 70x more than writing mapped memory (machine-limits notes), and glibc
// returns every large block (> 128 KiB by default) to the kernel on free(). A sparse direct
// solver that allocates its workspace in every numeric factorization then spends most of its
// time in page faults. Raising the mmap and trim thresholds makes glibc serve such blocks from
// the heap and keep them, so the second and later factorizations reuse mapped pages.
// Call once at program start (the fsci app, benchmarks and test mains do).
namespace fsci::core {

void keep_freed_memory_mapped();

}  // namespace fsci::core

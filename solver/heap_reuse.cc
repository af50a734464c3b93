#include "solver/heap_reuse.h"

#include <mutex>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace mcsp {

void KeepFreedHeapForReuse() {
#if defined(__GLIBC__)
  static std::once_flag once;
  std::call_once(once, [] {
    // Setting any of these turns glibc's own adaptive thresholds off, so set all three: keep
    // freed memory at the top of the heap (trim), grow it in steps that absorb a solve's
    // arrays (top pad), and serve arrays up to 4 MiB from the heap, not from a fresh mmap each
    // time. The solves' arrays are below that (humanoid and table solves made the same page
    // faults with 4 and 32 MiB); larger blocks, such as a peer's 20 MB sample that Cyclone's
    // receive thread allocates in an arena of its own, stay mmapped and go back to the kernel
    // when freed, where the heap of a thread arena would keep them (ReturnFreedHeap cannot
    // shrink a thread arena's top).
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_TOP_PAD, 16 << 20);
    mallopt(M_MMAP_THRESHOLD, 4 << 20);
    // One arena for all threads: Cyclone's receive thread allocates every sample it delivers,
    // and a thread arena's top is never given back (not even by malloc_trim), so a flood of
    // small samples left a worker tens of MB larger for good. The solving thread is the only
    // one that allocates much, so there is no contention to speak of.
    mallopt(M_ARENA_MAX, 1);
  });
#endif
}

void ReturnFreedHeap() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace mcsp

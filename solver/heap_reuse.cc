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
    // arrays (top pad), and serve arrays up to 32 MiB (glibc's maximum) from the heap, not from
    // a fresh mmap each time.
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_TOP_PAD, 16 << 20);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
  });
#endif
}

}  // namespace mcsp

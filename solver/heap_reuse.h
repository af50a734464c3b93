// How a solving process's heap treats the memory MUMPS frees after every call. A process-wide
// setting, so the programs that solve call it first thing in main; the library never does.
#pragma once

namespace mcsp {

// MUMPS allocates its work arrays at every factorization and solve and frees them on return.
// glibc by default gives the top of the heap back to the kernel whenever more than 128 KiB of
// it is free, so every Ipopt iteration paid for shrinking and regrowing the heap and for the
// kernel zeroing the pages again. Keeping up to 256 MiB of freed heap for reuse instead took a
// humanoid posture solve from about 130 page faults to 20 and made it about a sixth faster, in
// the same iterations (README, "The inverse stance solver"). Once per process; a no-op off
// glibc.
void KeepFreedHeapForReuse();

// Gives the heap's free pages back to the kernel now (malloc_trim): for a long-lived process
// after it drops something large — a worker when a plan ends or a scenario is refused — so
// that what a peer once made it hold is not kept for the process's lifetime. A no-op off glibc.
void ReturnFreedHeap();

}  // namespace mcsp

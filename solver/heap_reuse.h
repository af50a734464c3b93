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

}  // namespace mcsp

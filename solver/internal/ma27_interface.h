// Private: hands internal/kkt_ldlt.h to Ipopt as its MA27 linear solver. Debian's Ipopt 3.11 has
// no HSL solver compiled in but its run-time loader is: LSL_setMA27 registers four functions
// with MA27's calling convention, and `linear_solver ma27` then uses them. Only
// internal/ipopt_adapter.cc calls this.
#pragma once

namespace mcsp::internal {

// Registers the functions (once per process; later calls do nothing). Thread-safe.
void RegisterOwnMa27();

}  // namespace mcsp::internal

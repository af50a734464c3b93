#!/usr/bin/env bash
# The unit tests built with AddressSanitizer and UndefinedBehaviorSanitizer (clang 14,
# -DMCSP_SANITIZE=address,undefined) and run: the pure layers (core, io, solver, the MCAP
# format, wire conversion and message checks, the fleet scheduler on its in-memory channel and
# on simulated workers, the workers' admission bookkeeping and their loop on an in-memory
# channel), where a memory or undefined-behaviour error would hide. Any report fails the run. The multi-process tests stay
# in scripts/test.sh.
# Usage: scripts/sanitize.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build-asan}"
tests=(core_test io_test solver_test mcap_test wire_conversion_test fleet_scheduler_test
       work_admission_test worker_loop_test simulated_fleet_test plan_motion_test)
"$root/scripts/setup.sh" --fuzz
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMCSP_SANITIZE=address,undefined >/dev/null
cmake --build "$build" --target "${tests[@]}"
# Leaks are not counted: third-party singletons (protobuf, urdfdom, FCL) live until exit.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
for t in "${tests[@]}"; do
  started=$SECONDS
  # Timing figures printed by some tests mean nothing under the sanitizers.
  "$build/tests/$t" --gtest_brief=1 >"$build/$t.log" 2>&1 ||
    { tail -60 "$build/$t.log"; echo "FAIL: $t under the sanitizers"; exit 1; }
  echo "$t: $(grep -o '\[  PASSED  \] [0-9]* tests' "$build/$t.log"), $((SECONDS - started)) s, no report"
done

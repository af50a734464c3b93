#!/usr/bin/env bash
# The libFuzzer targets (tests/fuzz) built with AddressSanitizer and UndefinedBehaviorSanitizer
# (Debian's clang 14): every regression input in tests/fuzz/regressions/TARGET/ is replayed,
# then each target runs for SECONDS (default 60) from its seeds (the bundled scenarios, URDFs,
# and what fuzz_seeds writes: a plan, a recording, DDS samples) and the regressions. A crash, a
# sanitizer report or an uncaught exception fails the script and leaves the input in the build
# folder.
# Usage: scripts/fuzz.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
secs="${1:-60}"
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${2:-$root/build-fuzz}"
targets=(fuzz_scenario fuzz_urdf fuzz_plan fuzz_mcap fuzz_wire)
"$root/scripts/setup.sh" --fuzz

CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMCSP_FUZZ=ON -DMCSP_SANITIZE=address,undefined -DMCSP_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" --target "${targets[@]}" fuzz_seeds

# Leaks are not findings here: the loaders' caches and third-party singletons live until exit.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
seeds="$build/fuzz/seeds"
mkdir -p "$seeds/mcap" "$seeds/plan" "$seeds/wire"
"$build/fuzz/fuzz_seeds" "$seeds" >/dev/null 2>&1

seed_dirs() {
  case "$1" in
    fuzz_scenario) echo "$root/scenarios" "$root/tests/data" ;;
    fuzz_urdf) echo "$root/scenarios/models" "$root/tests/data" ;;
    fuzz_plan) echo "$seeds/plan" ;;
    fuzz_mcap) echo "$seeds/mcap" ;;
    fuzz_wire) echo "$seeds/wire" ;;
  esac
}

summary=""
for t in "${targets[@]}"; do
  regressions="$root/tests/fuzz/regressions/$t"
  if [ -d "$regressions" ] && [ -n "$(ls -A "$regressions")" ]; then
    "$build/fuzz/$t" "$regressions"/* >"$build/fuzz/$t.replay.log" 2>&1 ||
      { tail -40 "$build/fuzz/$t.replay.log"; echo "FAIL: $t on a regression input"; exit 1; }
  fi
  work="$build/fuzz/corpus/$t"
  mkdir -p "$work"
  log="$build/fuzz/$t.log"
  # shellcheck disable=SC2046
  if ! (cd "$build/fuzz" && "$build/fuzz/$t" -max_total_time="$secs" -print_final_stats=1 \
        -max_len=65536 -timeout=25 -rss_limit_mb=2048 "$work" $(seed_dirs "$t") \
        $([ -d "$regressions" ] && echo "$regressions") >"$log" 2>&1); then
    tail -60 "$log"
    echo "FAIL: $t (the input is in $build/fuzz/crash-* / timeout-* / oom-*)"
    exit 1
  fi
  runs=$(grep -o "stat::number_of_executed_units: *[0-9]*" "$log" | grep -o "[0-9]*$" || echo "?")
  rate=$(grep -o "stat::average_exec_per_sec: *[0-9]*" "$log" | grep -o "[0-9]*$" || echo "?")
  summary+="$t: $runs executions in $secs s ($rate/s), no crash"$'\n'
done
printf "%s" "$summary"

# Sourced by the shell tests that start fleet processes: what they share for stopping them and
# for failing with their logs. The sourcing script sets `tmp` (its temporary folder, where each
# process logs to NAME.log) and appends every background pid to the array `pids`.

# SIGTERM to every process started, up to 5 s for them to exit, then SIGKILL to what is left;
# each is waited for, so none outlives the test as a zombie or an orphan.
stop_all() {
  local p alive
  for p in "${pids[@]+"${pids[@]}"}"; do kill -TERM "$p" 2>/dev/null; done
  for _ in $(seq 50); do
    alive=0
    for p in "${pids[@]+"${pids[@]}"}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ "$alive" -eq 0 ] && break
    sleep 0.1
  done
  for p in "${pids[@]+"${pids[@]}"}"; do
    kill -KILL "$p" 2>/dev/null
    wait "$p" 2>/dev/null
  done
  pids=()
}

# The reason, then the end of every log of this run.
fail() {
  echo "FAIL: $*"
  for f in "$tmp"/*.log; do
    [ -e "$f" ] || continue
    echo "--- $(basename "$f")"
    tail -20 "$f"
  done
  exit 1
}

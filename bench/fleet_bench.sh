#!/usr/bin/env bash
# The DDS fleet's cost and gain on one scenario (default biped_terrain), in one run so the
# ratios compare like with like:
#   overhead = fleet with one solving process (--workers 0: the agent alone) / --in-process
#   speedup  = --in-process / fleet with one agent + W joint solver workers (default W=1:
#              two solving processes fill a 2-core machine)
# Times are the planner's wall time (the summary line) and the whole command's (with the fleet's
# start and stop). Every fleet plan is compared with the in-process plan.
# usage: bench/fleet_bench.sh [SCENARIO] [W]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin="$here/build/bin"
scenario="${1:-$here/scenarios/biped_terrain.pbtxt}"
w="${2:-1}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

run() {  # name, args...: prints "planner_wall command_wall"
  local name="$1"; shift
  local t0 t1 line
  t0=$(date +%s.%N)
  line=$("$bin/mcsp-plan" "$scenario" --quiet --out "$tmp/$name.pbtxt" "$@" 2>"$tmp/$name.err" | head -1)
  t1=$(date +%s.%N)
  local wall
  wall=$(sed -n 's/.*wall time \([0-9.]*\) s.*/\1/p' <<<"$line")
  echo "$wall $(awk "BEGIN{print $t1 - $t0}")"
  echo "  $name: $line" >&2
}
div() { awk "BEGIN{print $1 / $2}"; }
same() { diff <(grep -v '_time_s' "$tmp/in-process.pbtxt") <(grep -v '_time_s' "$tmp/$1.pbtxt") >/dev/null && echo same || echo DIFFERENT; }

echo "scenario: $(basename "$scenario"), $(nproc) cores, $(date -u +%F)"
read -r a_plan a_cmd < <(run in-process --in-process)
read -r b_plan b_cmd < <(run workers0 --workers 0)
read -r c_plan c_cmd < <(run "workers$w" --workers "$w")
printf '%-28s %10s %10s %s\n' "mode" "planner s" "command s" "plan vs in-process"
printf '%-28s %10.2f %10.2f %s\n' "--in-process" "$a_plan" "$a_cmd" "-"
printf '%-28s %10.2f %10.2f %s\n' "fleet, agent alone" "$b_plan" "$b_cmd" "$(same workers0)"
printf '%-28s %10.2f %10.2f %s\n' "fleet, agent + $w solver(s)" "$c_plan" "$c_cmd" "$(same "workers$w")"
printf 'overhead (agent alone / in-process): planner %.3f, command %.3f   (target <= 1.05)\n' \
  "$(div "$b_plan" "$a_plan")" "$(div "$b_cmd" "$a_cmd")"
printf 'speedup (in-process / agent + %s): planner %.2fx, command %.2fx   (target >= 1.8)\n' "$w" \
  "$(div "$a_plan" "$c_plan")" "$(div "$a_cmd" "$c_cmd")"

#!/usr/bin/env bash
# mcsp-plan as users meet it: exit 0 and plan files on success, 1 when the limits stop it (the
# JSON then shows the stance closest to the goal; no plan file), 2 on bad input. --log-dir DIR:
# one log per child of the local fleet (agent-ROBOT.log, solver-N.log, coordinator.log with the
# coordinator's log), fleet.txt naming each child's role, id, pid and log and how it ended, the
# result line still on the terminal; a DIR that cannot be made is bad input naming --log-dir.
set -u
plan="$1"
scenario="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

out=$("$plan" "$scenario" --quiet --out "$tmp/p.pbtxt" --json "$tmp/p.json" 2>&1); rc=$?
[ "$rc" -eq 0 ] || fail "plan exited $rc: $out"
grep -q "solved" <<<"$out" || fail "no solved line: $out"
[ -s "$tmp/p.pbtxt" ] && [ -s "$tmp/p.json" ] || fail "plan files missing"
grep -q '"status": "solved"' "$tmp/p.json" || fail "json status"
grep -q "PLAN_SOLVED" "$tmp/p.pbtxt" || fail "pbtxt status"

out=$("$plan" "$scenario" --quiet --max-expansions 1 --json "$tmp/q.json" 2>&1); rc=$?
[ "$rc" -eq 1 ] || fail "expansion limit exited $rc: $out"
[ -s "$tmp/q.json" ] || fail "no closest-stance JSON for a run stopped short"
grep -q '"status": "expansion limit"' "$tmp/q.json" || fail "closest-stance JSON status"
out=$("$plan" "$scenario" --quiet --max-expansions 1 --out "$tmp/q.pbtxt" 2>&1); rc=$?
[ ! -e "$tmp/q.pbtxt" ] || fail "a plan file was written for a run that found no plan"

out=$("$plan" "$tmp/absent.pbtxt" 2>&1); rc=$?
[ "$rc" -eq 2 ] || fail "missing scenario exited $rc"
out=$("$plan" "$scenario" --time-limit soon 2>&1); rc=$?
[ "$rc" -eq 2 ] || fail "bad option exited $rc"
out=$("$plan" "$scenario" --out "$tmp/p.txt" --quiet 2>&1); rc=$?
[ "$rc" -eq 2 ] || fail "bad plan extension exited $rc: $out"

out=$("$plan" "$scenario" --quiet --workers 1 --log-dir "$tmp/logs" 2>&1); rc=$?
[ "$rc" -eq 0 ] || fail "plan exited $rc: $out"
grep -q "biped_flat: solved" <<<"$out" || fail "no result line on the terminal: $out"
for f in agent-hrp2.log solver-1.log coordinator.log fleet.txt; do
  [ -s "$tmp/logs/$f" ] || fail "no $f in the log folder: $(ls "$tmp/logs")"
done
grep -q "ready" "$tmp/logs/solver-1.log" || fail "the solver's log has no ready line"
grep -q "worker solver-1 joined" "$tmp/logs/coordinator.log" ||
  fail "the coordinator's log does not show the solver joining: $(cat "$tmp/logs/coordinator.log")"
for who in "agent agent-hrp2" "solver solver-1" "coordinator coordinator"; do
  grep -Eq "^$who pid [0-9]+ log $tmp/logs/${who#* }.log$" "$tmp/logs/fleet.txt" ||
    fail "fleet.txt does not list $who: $(cat "$tmp/logs/fleet.txt")"
done
grep -Eq "^coordinator pid [0-9]+ ended with status 0$" "$tmp/logs/fleet.txt" ||
  fail "fleet.txt does not say how the coordinator ended: $(cat "$tmp/logs/fleet.txt")"
grep -Eq "^solver-1 pid [0-9]+ ended with status 0$" "$tmp/logs/fleet.txt" ||
  fail "fleet.txt does not say how the solver ended: $(cat "$tmp/logs/fleet.txt")"

: >"$tmp/a-file"
out=$("$plan" "$scenario" --quiet --log-dir "$tmp/a-file/logs" 2>&1); rc=$?
[ "$rc" -eq 2 ] || fail "an impossible --log-dir exited $rc: $out"
grep -q -- "--log-dir" <<<"$out" || fail "the error does not name --log-dir: $out"
echo ok

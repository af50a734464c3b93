#!/usr/bin/env bash
# A coupled scenario planned end to end through the DDS fleet: table_carry shortened to a table
# carried 0.4 m (the full 1 m runs in mcsp-bench-plans). Every query moves both humanoids and
# the table, so the joint solver worker must take coupled solves; the plan file must pass
# mcsp-validate. Then the quasi-static motion of its first two transitions (issue 22) through
# the fleet: coupled again, so on the joint solver worker; it equals the in-process motion and
# validates. mcsp-plan stops its fleet itself; a bounded timeout stops mcsp-plan.
set -u
bin=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; tail -30 "$tmp/plan.log"; exit 1; }

ln -s "$src/scenarios/models" "$tmp/models"
sed 's/^      position { x: 1.0 }$/      position { x: 0.4 }/' "$src/scenarios/table_carry.pbtxt" \
  > "$tmp/table_short.pbtxt"
grep -q '^      position { x: 0.4 }$' "$tmp/table_short.pbtxt" || fail "goal not shortened"

timeout --kill-after=20 400 "$bin/mcsp-plan" "$tmp/table_short.pbtxt" --workers 1 \
  --time-limit 300 --quiet --verbose-workers --out "$tmp/plan.pbtxt" >"$tmp/plan.log" 2>&1
rc=$?
[ "$rc" -eq 0 ] || fail "mcsp-plan exited $rc"
grep -q "table_carry: solved" "$tmp/plan.log" || fail "no solved line"
# Coupled queries go to the joint solver worker first.
grep -q '^\[solver solver-1\] request [0-9]* attempt 1 (type 3 add hrp2' "$tmp/plan.log" ||
  fail "the joint solver worker solved no coupled query"
"$bin/mcsp-validate" "$tmp/table_short.pbtxt" "$tmp/plan.pbtxt" >"$tmp/validate.log" 2>&1 ||
  { cat "$tmp/validate.log"; fail "the plan does not validate"; }
grep -h "solved" "$tmp/plan.log" | grep -v '^\['

# The plan's first three steps: a plan of its own (each step follows from the one before).
python3 - "$tmp/plan.pbtxt" "$tmp/first.pbtxt" <<'PY'
import sys
out, steps, inside = [], 0, False
for line in open(sys.argv[1]):
    if line.startswith("step {"):
        steps += 1
        inside = True
    if not inside or steps <= 3:
        out.append(line)
    if inside and line.startswith("}"):
        inside = False
assert steps >= 3, "the plan has fewer than three steps"
open(sys.argv[2], "w").write("".join(out))
PY
timeout --kill-after=20 400 "$bin/mcsp-motion" "$tmp/table_short.pbtxt" "$tmp/first.pbtxt" \
  --workers 1 --quiet --verbose-workers --out "$tmp/motion.pbtxt" >"$tmp/plan.log" 2>&1 ||
  fail "mcsp-motion through the fleet exited $?"
grep -q '^\[solver solver-1\] request [0-9]* attempt 1 (type 1' "$tmp/plan.log" ||
  fail "the joint solver worker solved no coupled motion query"
timeout 400 "$bin/mcsp-motion" "$tmp/table_short.pbtxt" "$tmp/first.pbtxt" --in-process --quiet \
  --out "$tmp/motion_in.pbtxt" >"$tmp/in.log" 2>&1 || { cat "$tmp/in.log"; fail "in-process motion"; }
grep -v solve_time_s "$tmp/motion.pbtxt" >"$tmp/a"
grep -v solve_time_s "$tmp/motion_in.pbtxt" >"$tmp/b"
cmp -s "$tmp/a" "$tmp/b" || fail "the fleet's motion differs from the in-process one"
"$bin/mcsp-validate" "$tmp/table_short.pbtxt" "$tmp/motion.pbtxt" >"$tmp/validate.log" 2>&1 ||
  { cat "$tmp/validate.log"; fail "the motion does not validate"; }
grep -h "motion:" "$tmp/plan.log" "$tmp/in.log"
echo ok

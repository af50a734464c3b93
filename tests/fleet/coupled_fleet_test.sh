#!/usr/bin/env bash
# A coupled scenario planned end to end through the DDS fleet: table_carry shortened to a table
# carried 0.4 m (the full 1 m runs in mcsp-bench-plans). Every query moves both humanoids and
# the table, so the joint solver worker must take coupled solves; the plan file must pass
# mcsp-validate. mcsp-plan stops its fleet itself; a bounded timeout stops mcsp-plan.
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
echo ok

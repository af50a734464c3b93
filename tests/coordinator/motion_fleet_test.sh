#!/usr/bin/env bash
# The quasi-static motion of a bundled scenario's plan (issue 22) through a local fleet (its
# agents and one joint solver worker) and in-process: every transition has a motion, the two
# plan files are equal (solve times aside), and mcsp-validate accepts it.
set -u
plan_bin="$1"
motion="$2"
validate="$3"
scenario="$4"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

timeout 600 "$plan_bin" "$scenario" --in-process --quiet --out "$tmp/p.pbtxt" || fail "planning"
out=$(timeout --kill-after=20 900 "$motion" "$scenario" "$tmp/p.pbtxt" --workers 1 --quiet \
  --out "$tmp/fleet.pbtxt" 2>&1) || { echo "$out" | grep -v '^\['; fail "fleet motion"; }
grep "motion" <<<"$out" | grep -v '^\['
out=$(timeout 900 "$motion" "$scenario" "$tmp/p.pbtxt" --in-process --quiet \
  --out "$tmp/in.pbtxt" 2>&1) || { echo "$out"; fail "in-process motion"; }
echo "$out"
grep -v solve_time_s "$tmp/in.pbtxt" >"$tmp/a"
grep -v solve_time_s "$tmp/fleet.pbtxt" >"$tmp/b"
cmp -s "$tmp/a" "$tmp/b" || fail "the fleet's motion differs from the in-process one"
"$validate" "$scenario" "$tmp/fleet.pbtxt" >"$tmp/v.log" 2>&1 || { cat "$tmp/v.log"; fail "invalid"; }
grep "^motion" "$tmp/v.log"
echo ok

#!/usr/bin/env bash
# mcsp-plan as users meet it: exit 0 and plan files on success, 1 when the limits stop it (the
# JSON then shows the stance closest to the goal; no plan file), 2 on bad input.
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
echo ok

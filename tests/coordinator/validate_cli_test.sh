#!/usr/bin/env bash
# mcsp-validate: a planned biped_flat validates; the same plan with its first base height
# changed by hand is rejected; a plan for another scenario is bad input.
set -u
plan_bin="$1"
validate="$2"
src="$3"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
scenario="$src/scenarios/biped_flat.pbtxt"

"$plan_bin" "$scenario" --quiet --out "$tmp/p.pbtxt" >/dev/null || fail "planning failed"
out=$("$validate" "$scenario" "$tmp/p.pbtxt" 2>&1); rc=$?
[ "$rc" -eq 0 ] || fail "valid plan exited $rc: $out"
grep -q "^valid" <<<"$out" || fail "no verdict: $out"

# Lift the robot of step 0 by 10 cm: its soles leave the ground.
python3 - "$tmp/p.pbtxt" "$tmp/bad.pbtxt" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
# First base position z of the first step.
m = re.search(r"(base \{\s*position \{\s*x: [^\n]*\n\s*y: [^\n]*\n\s*z: )([-0-9.e]+)", text)
assert m, "no base position"
z = float(m.group(2)) + 0.1
open(sys.argv[2], "w").write(text[:m.start(2)] + repr(z) + text[m.end(2):])
PY
out=$("$validate" "$scenario" "$tmp/bad.pbtxt" 2>&1); rc=$?
[ "$rc" -eq 1 ] || fail "corrupted plan exited $rc: $out"
grep -q "FAIL step 0: contact" <<<"$out" || fail "corruption not named: $out"

out=$("$validate" "$src/scenarios/biped_terrain.pbtxt" "$tmp/p.pbtxt" 2>&1); rc=$?
[ "$rc" -eq 2 ] || fail "plan of another scenario exited $rc: $out"
out=$("$validate" "$scenario" "$tmp/absent.pbtxt" 2>&1); rc=$?
[ "$rc" -eq 2 ] || fail "missing plan exited $rc"
echo ok

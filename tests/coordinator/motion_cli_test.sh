#!/usr/bin/env bash
# mcsp-motion (issue 22): the motion of a planned biped_flat through a local fleet (an agent and
# one joint solver worker) equals the in-process one, sample for sample; mcsp-validate accepts
# it and names a motion sample changed by hand; bad arguments are exit 2 with the flag named.
set -u
plan_bin="$1"
motion="$2"
validate="$3"
src="$4"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
scenario="$src/scenarios/biped_flat.pbtxt"

"$plan_bin" "$scenario" --in-process --quiet --out "$tmp/p.pbtxt" >/dev/null || fail "planning failed"
out=$("$motion" "$scenario" "$tmp/p.pbtxt" --in-process --quiet --out "$tmp/in.pbtxt" \
  --json "$tmp/in.json" 2>&1) || fail "in-process motion: $out"
echo "$out"
grep -q "motion valid" <<<"$out" || fail "no verdict: $out"
out=$("$motion" "$scenario" "$tmp/p.pbtxt" --workers 1 --quiet --out "$tmp/fleet.pbtxt" 2>&1) ||
  fail "fleet motion: $out"
grep "motion:" <<<"$out"
# The same motion, whoever solved it (solve times aside).
grep -v solve_time_s "$tmp/in.pbtxt" >"$tmp/a"
grep -v solve_time_s "$tmp/fleet.pbtxt" >"$tmp/b"
cmp -s "$tmp/a" "$tmp/b" || fail "the fleet's motion differs from the in-process one"
grep -q '"lift_off"' "$tmp/in.json" || fail "the JSON holds no lift-off sample"

out=$("$validate" "$scenario" "$tmp/fleet.pbtxt" 2>&1); rc=$?
[ "$rc" -eq 0 ] || fail "valid motion exited $rc: $out"
grep -q "^motion  *8 transitions" <<<"$out" || fail "motion not checked: $out"

# Move one transfer sample's root by 5 cm: its soles leave the ground.
python3 - "$tmp/fleet.pbtxt" "$tmp/bad.pbtxt" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
start = text.index('phase: "transfer"')
m = re.compile(r"(position \{\s*x: [^\n]*\n\s*y: [^\n]*\n\s*z: )([-0-9.e]+)").search(text, start)
assert m, "no base position in a transfer sample"
open(sys.argv[2], "w").write(text[:m.start(2)] + repr(float(m.group(2)) + 0.05) + text[m.end(2):])
PY
out=$("$validate" "$scenario" "$tmp/bad.pbtxt" 2>&1); rc=$?
[ "$rc" -eq 1 ] || fail "corrupted motion exited $rc: $out"
grep -q "FAIL motion transition .*(transfer)" <<<"$out" || fail "corruption not named: $out"

# Bad input: a clearance inside the collision margin, a missing plan, another scenario's plan.
out=$("$motion" "$scenario" "$tmp/p.pbtxt" --in-process --clearance 0.001 2>&1); rc=$?
[ "$rc" -eq 2 ] || fail "--clearance 0.001 exited $rc: $out"
grep -q "clearance" <<<"$out" || fail "the clearance not named: $out"
out=$("$motion" "$scenario" "$tmp/p.pbtxt" --in-process --clearance -1 2>&1); rc=$?
[ "$rc" -eq 2 ] || fail "--clearance -1 exited $rc: $out"
out=$("$motion" "$scenario" "$tmp/absent.pbtxt" --in-process 2>&1); rc=$?
[ "$rc" -eq 2 ] || fail "missing plan exited $rc: $out"
out=$("$motion" "$src/scenarios/biped_terrain.pbtxt" "$tmp/p.pbtxt" --in-process 2>&1); rc=$?
[ "$rc" -eq 2 ] || fail "plan of another scenario exited $rc: $out"
echo ok

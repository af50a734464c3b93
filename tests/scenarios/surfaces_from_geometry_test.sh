#!/usr/bin/env bash
# Contact surfaces proposed from the geometry, used as they are: mcsp-surfaces finds DRC-Hubo's
# soles on its ankle meshes (Debian's dart-doc package) and the tops of a terrain's patches;
# the soles pasted into the walk scenario in place of the hand-measured ones plan and validate.
# Usage: surfaces_from_geometry_test.sh BIN_DIR SOURCE_DIR
set -u
bin=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

urdf=/usr/share/doc/dart/data/urdf/drchubo/drchubo.urdf
[ -f "$urdf" ] || fail "no $urdf: scripts/setup.sh installs Debian's dart-doc"

# Soles: the largest face of each ankle-roll link, facing down at the neutral posture, on the
# mesh's flat bottom (z = -0.1371 in the link frame, measured by hand for drchubo_walk.pbtxt).
for side in L R; do
  "$bin/mcsp-surfaces" "$urdf" --link "Body_${side}AR" >"$tmp/$side.txt" 2>&1 ||
    { cat "$tmp/$side.txt"; fail "mcsp-surfaces --link Body_${side}AR"; }
  grep -q "^# drchubo/Body_${side}AR .*normal at the neutral posture (.*, -1.00)" "$tmp/$side.txt" ||
    { cat "$tmp/$side.txt"; fail "Body_${side}AR: the proposed face does not face down"; }
  grep -Eq "position \{ x: 0\.03[0-9]* y: -?0\.005[0-9]* z: -0\.1371" "$tmp/$side.txt" ||
    { cat "$tmp/$side.txt"; fail "Body_${side}AR: the face is not the sole"; }
done

# Terrain: every patch of the generated hill faces up, slopes included (up to 45 degrees).
"$bin/mcsp-surfaces" "$src/scenarios/models/hill_terrain.urdf" --environment >"$tmp/hill.txt" ||
  fail "mcsp-surfaces --environment"
n=$(grep -c "^surface {" "$tmp/hill.txt")
[ "$n" -eq 7 ] || { cat "$tmp/hill.txt"; fail "$n patch tops, expected 7"; }

# Bad input: exit 2 with the reason.
out=$("$bin/mcsp-surfaces" "$urdf" --link NoSuchLink 2>&1); rc=$?
[ "$rc" -eq 2 ] && grep -q "no link 'NoSuchLink'" <<<"$out" || fail "unknown link: rc $rc: $out"
out=$("$bin/mcsp-surfaces" "$tmp/none.urdf" 2>&1); rc=$?
[ "$rc" -eq 2 ] && grep -q "none.urdf" <<<"$out" || fail "missing URDF: rc $rc: $out"

# The walk with the proposed soles instead of the hand-measured ones.
mkdir -p "$tmp/third_party"
ln -s "$src/tests/data/floor.urdf" "$tmp/floor.urdf"
python3 - "$src/tests/data/third_party/drchubo_walk.pbtxt" "$tmp/L.txt" "$tmp/R.txt" \
  >"$tmp/third_party/walk.pbtxt" <<'PY' || fail "could not splice the soles in"
import re, sys
text = open(sys.argv[1]).read()
# Drop the hand-written sole surfaces (blocks naming l_sole / r_sole).
text, n = re.subn(r'(?ms)^surface \{\s*name: "[lr]_sole".*?^\}\n', "", text)
assert n == 2, n
for path, name in ((sys.argv[2], "l_sole"), (sys.argv[3], "r_sole")):
    proposed = open(path).read()
    first = re.search(r"(?ms)^surface \{.*?^\}\n", proposed).group(0)
    text += re.sub(r'name: "[^"]*"', f'name: "{name}"', first, count=1)
print(text)
PY
"$bin/mcsp-check" "$tmp/third_party/walk.pbtxt" >"$tmp/check.log" 2>&1 ||
  { cat "$tmp/check.log"; fail "mcsp-check of the spliced scenario"; }
grep -q "warning" "$tmp/check.log" && { cat "$tmp/check.log"; fail "mcsp-check warns"; }
timeout --kill-after=10 300 "$bin/mcsp-plan" "$tmp/third_party/walk.pbtxt" --in-process --quiet \
  --time-limit 240 --out "$tmp/plan.pbtxt" >"$tmp/plan.log" 2>&1
rc=$?
cat "$tmp/plan.log"
[ "$rc" -eq 0 ] || fail "mcsp-plan exited $rc"
"$bin/mcsp-validate" "$tmp/third_party/walk.pbtxt" "$tmp/plan.pbtxt" >"$tmp/validate.log" 2>&1 ||
  { cat "$tmp/validate.log"; fail "the plan does not validate"; }
echo ok

#!/usr/bin/env bash
# A third-party fixed-base arm with meshes, planned through the DDS fleet: Barrett's WAM, read
# where Debian's dart-doc package puts it (its package herb_description is Debian's urdf/wam
# folder), reaches from its ready pose down to a table and presses its flange on it. The flange
# surface is the one mcsp-surfaces proposes; the plan must validate with collision pairs checked.
# Usage: third_party_arm_test.sh BIN_DIR SOURCE_DIR [MCSP_VIEW]
set -u
bin=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
view="${3:-}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; [ -f "$tmp/plan.log" ] && tail -30 "$tmp/plan.log"; exit 1; }
. "$(dirname "$0")/plan_and_validate.sh"

wam=/usr/share/doc/dart/data/urdf/wam
[ -f "$wam/wam.urdf" ] || fail "no $wam/wam.urdf: scripts/setup.sh installs Debian's dart-doc"
scenario="$src/tests/data/third_party/wam_table.pbtxt"

# The scenario's flange is mcsp-surfaces' proposal for the last link: its tool flange at
# z = 0.078, facing up with the arm straight (not the face it is mounted by, at z = 0.047).
"$bin/mcsp-surfaces" "$wam/wam.urdf" --link /wam7 --package "herb_description=$wam" \
  >"$tmp/surfaces.txt" 2>&1 || { cat "$tmp/surfaces.txt"; fail "mcsp-surfaces"; }
grep -q "position { x: 0 y: [-0-9.e]* z: 0.0780391 }" "$tmp/surfaces.txt" ||
  { cat "$tmp/surfaces.txt"; fail "the proposed face is not the flange"; }

"$bin/mcsp-check" "$scenario" >"$tmp/check.log" 2>&1 || { cat "$tmp/check.log"; fail "mcsp-check"; }
grep -q "wam .* 8 mesh hulls" "$tmp/check.log" || { cat "$tmp/check.log"; fail "no mesh hulls"; }

plan_and_validate "$scenario" wam_table 10 200
# The last stance presses the flange on the table, its centre within 3 cm of the target.
python3 - "$tmp/plan.json" <<'PY' || fail "the flange is not on the table at the target"
import json, sys
steps = json.load(open(sys.argv[1]))["steps"]
c = [c for c in steps[-1]["contacts"] if c["surface1"] == "flange" and c["robot2"] == "table"]
pts = c[0]["points"] if c else []
mid = [sum(p[i] for p in pts) / len(pts) for i in range(3)] if pts else [9, 9, 9]
print("flange centre on the table at (%.3f, %.3f, %.3f)" % tuple(mid))
sys.exit(0 if abs(mid[0] - 0.75) < 0.03 and abs(mid[1] - 0.15) < 0.03 and abs(mid[2] - 0.3) < 1e-3 else 1)
PY

if [ -n "$view" ]; then
  "$view" "$tmp/plan.json" --png "$tmp/png" --size 320x320 >"$tmp/view.log" 2>&1 ||
    { cat "$tmp/view.log"; fail "mcsp-view"; }
fi
echo ok

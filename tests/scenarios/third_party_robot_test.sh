#!/usr/bin/env bash
# A third-party humanoid described with meshes, planned end to end through the DDS fleet:
# DRC-Hubo, read where Debian's dart-doc package puts it (nothing of it is copied into the
# tree), walks to a 15 cm platform 0.6 m ahead and steps up onto it. Every step must validate
# with its collision pairs actually checked, and the strip must show the robot.
# Usage: third_party_robot_test.sh BIN_DIR SOURCE_DIR [MCSP_VIEW]
set -u
bin=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
view="${3:-}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; [ -f "$tmp/plan.log" ] && tail -30 "$tmp/plan.log"; exit 1; }
. "$(dirname "$0")/plan_and_validate.sh"

urdf=/usr/share/doc/dart/data/urdf/drchubo/drchubo.urdf
[ -f "$urdf" ] || fail "no $urdf: scripts/setup.sh installs Debian's dart-doc"
scenario="$src/tests/data/third_party/drchubo_step.pbtxt"

"$bin/mcsp-check" "$scenario" >"$tmp/check.log" 2>&1 || { cat "$tmp/check.log"; fail "mcsp-check"; }
grep -q "drchubo .* 52 mesh hulls" "$tmp/check.log" || fail "the meshes did not become hulls"

plan_and_validate "$scenario" drchubo_step 1000 500
# The robot ends on the platform: its last stance has both soles on platform/top.
python3 - "$tmp/plan.json" <<'PY' || fail "the last stance is not on the platform"
import json, sys
steps = json.load(open(sys.argv[1]))["steps"]
on = {(c["surface1"], c["robot2"]) for c in steps[-1]["contacts"]}
sys.exit(0 if on == {("l_sole", "platform"), ("r_sole", "platform")} else 1)
PY

if [ -n "$view" ]; then
  # mcsp-view exits 1 when a robot has nothing to draw; the pictures must also differ from the
  # empty background where the robot stands (the middle of the frame).
  "$view" "$tmp/plan.json" --png "$tmp/png" --steps 0 --size 320x320 >"$tmp/view.log" 2>&1 ||
    { cat "$tmp/view.log"; fail "mcsp-view"; }
  node --input-type=module - "$tmp/png/step_000.png" "$src/viewer/node_modules/pngjs/lib/png.js" <<'JS' ||
import { readFileSync } from 'node:fs';
const { PNG } = await import(process.argv[3]);
const png = PNG.sync.read(readFileSync(process.argv[2]));
// Grey robot pixels (r = g = b, not the page's background #eef0f3) in the middle third.
let robot = 0;
for (let y = Math.floor(png.height / 3); y < (2 * png.height) / 3; ++y) {
  for (let x = Math.floor(png.width / 3); x < (2 * png.width) / 3; ++x) {
    const i = 4 * (y * png.width + x);
    const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
    if (Math.abs(r - g) < 6 && Math.abs(g - b) < 6 && r > 60 && r < 225) ++robot;
  }
}
console.log(`robot pixels in the middle third: ${robot}`);
process.exit(robot > 200 ? 0 : 1);
JS
    fail "step 0 shows no robot"
fi
echo ok

#!/usr/bin/env bash
# Hostile input at every command's boundary (issue 16): each bad number, file or flag exits 2
# with a message naming where it is, and nothing aborts, hangs or reads without end.
# Usage: hostile_input_test.sh BIN_DIR SOURCE_DIR
set -u
bin="$1"
src=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# expect_refused DESCRIPTION PATTERN COMMAND...: exit 2 within 60 s, a line matching PATTERN.
expect_refused() {
  local what="$1" pattern="$2"
  shift 2
  local out rc
  out=$(timeout 60 "$@" 2>&1 </dev/null); rc=$?
  [ "$rc" -eq 2 ] || fail "$what: exit $rc, expected 2: $out"
  grep -Eq -- "$pattern" <<<"$out" || fail "$what: no line matching '$pattern' in: $out"
  echo "ok: $what"
}

# The scenarios' folder layout, so relative URDF paths still resolve.
for entry in "$src"/scenarios/*; do ln -s "$entry" "$tmp/"; done
scenario="$src/scenarios/biped_flat.pbtxt"

# Non-finite numbers in a scenario, each named with file:line:col and its field.
edit() {  # edit NAME SED_EXPRESSION: a copy of biped_flat with one edit, its path on stdout
  sed "$2" "$scenario" >"$tmp/$1.pbtxt"
  cmp -s "$scenario" "$tmp/$1.pbtxt" && fail "edit $1 changed nothing"
  echo "$tmp/$1.pbtxt"
}
f=$(edit nan_vertex '0,/vertex { x: 5 y: -5 }/s//vertex { x: nan y: -5 }/')
line=$(grep -n "x: nan" "$f" | cut -d: -f1)
expect_refused "nan vertex" "^$f:$line:[0-9]+: surface\[0\]\.vertex\[0\]\.x: nan is not a finite number" \
  "$bin/mcsp-check" "$f"
expect_refused "nan vertex, mcsp-plan" "surface\[0\]\.vertex\[0\]\.x: nan is not a finite number" \
  "$bin/mcsp-plan" "$f" --in-process
f=$(edit big_friction '0,/friction: [0-9.]*/s//friction: 1e309/')
expect_refused "friction 1e309" "surface\[0\]\.friction: inf is not a finite number" "$bin/mcsp-check" "$f"
f=$(edit inf_base '0,/z: 0\.[0-9]*/s//z: -inf/')
expect_refused "infinite start or goal number" "(start_configuration|goal).*: -inf is not a finite number" \
  "$bin/mcsp-check" "$f"
f=$(edit long_limit 's/time_limit_s: [0-9.]*/time_limit_s: 1e308/')
expect_refused "time_limit_s 1e308" "planner\.time_limit_s: must be at most" "$bin/mcsp-check" "$f"

# Files that are not regular: refused at once (a pipe would block, /dev/zero never ends).
mkfifo "$tmp/pipe"
expect_refused "scenario /dev/zero" "/dev/zero: is a device, not a scenario file" "$bin/mcsp-check" /dev/zero
expect_refused "scenario pipe" "pipe: is a pipe, not a scenario file" "$bin/mcsp-check" "$tmp/pipe"
expect_refused "scenario directory" "is a directory, not a scenario file" "$bin/mcsp-check" "$tmp"
expect_refused "URDF /dev/zero" "/dev/zero: is a device, not a URDF file" "$bin/mcsp-surfaces" /dev/zero
expect_refused "recording /dev/zero" "/dev/zero: is a device, not a recording file" \
  "$bin/mcsp-replay" /dev/zero
expect_refused "plan /dev/zero" "/dev/zero: is a device, not a plan file" \
  "$bin/mcsp-validate" "$scenario" /dev/zero

# A plan with a NaN in a stance: refused when read, never called valid.
"$bin/mcsp-plan" "$scenario" --in-process --quiet --out "$tmp/plan.pbtxt" >/dev/null 2>&1 ||
  fail "biped_flat did not plan"
"$bin/mcsp-validate" "$scenario" "$tmp/plan.pbtxt" >/dev/null 2>&1 || fail "the sound plan is not valid"
sed '0,/    x: [-0-9.e]*/s//    x: nan/' "$tmp/plan.pbtxt" >"$tmp/nan_plan.pbtxt"
line=$(grep -n "x: nan" "$tmp/nan_plan.pbtxt" | cut -d: -f1)
expect_refused "plan with x: nan" "^$tmp/nan_plan.pbtxt:$line:[0-9]+: step\[[0-9]+\]\.contact\[[0-9]+\]\.x: nan" \
  "$bin/mcsp-validate" "$scenario" "$tmp/nan_plan.pbtxt"
sed '0,/value: [-0-9.e]*/s//value: inf/' "$tmp/plan.pbtxt" >"$tmp/inf_plan.pbtxt"
expect_refused "plan with an infinite joint" "value: inf is not a finite number|\.value: inf" \
  "$bin/mcsp-validate" "$scenario" "$tmp/inf_plan.pbtxt"

# Flags.
for limit in inf 1e308 nan -1 0 ""; do
  expect_refused "--time-limit '$limit'" "--time-limit wants seconds in \(0, 864000\]" \
    "$bin/mcsp-plan" "$scenario" --in-process --time-limit "$limit"
done
expect_refused "--tag with '<'" "--tag: a tag may hold only" "$bin/mcsp-plan" "$scenario" --tag 'a<b'
long=$(head -c 65540 /dev/zero | tr '\0' x)
expect_refused "--tag of 65,540 characters" "--tag: a tag of 65540 characters" \
  "$bin/mcsp-plan" "$scenario" --tag "$long"
expect_refused "mcsp-solver --tag with '&'" "--tag: a tag may hold only" "$bin/mcsp-solver" --tag 'x&y'
expect_refused "mcsp-agent --tag too long" "--tag: a tag of 65540 characters" \
  "$bin/mcsp-agent" --robot hrp2 --tag "$long"
expect_refused "--domain 233" "--domain wants" "$bin/mcsp-plan" "$scenario" --domain 233
# Environment variables, checked with the flags.
long_tag="<Discovery><Tag>$(head -c 70000 /dev/zero | tr '\0' x)</Tag></Discovery>"
CYCLONEDDS_URI="$long_tag" expect_refused "CYCLONEDDS_URI with a 70,000-character tag" \
  "a Discovery/Tag of 70000 characters" "$bin/mcsp-solver" --domain 7
CYCLONEDDS_URI="$long_tag" expect_refused "mcsp-record, CYCLONEDDS_URI with a long tag" \
  "a Discovery/Tag of 70000 characters" "$bin/mcsp-record" -o "$tmp/r.mcap"
CYCLONEDDS_URI="file:///dev/zero" expect_refused "CYCLONEDDS_URI of /dev/zero" \
  "CYCLONEDDS_URI: /dev/zero: is .*, not a Cyclone configuration file" "$bin/mcsp-agent" --robot x
expect_refused "--profile of a folder" "CYCLONEDDS_URI: $tmp: is .*, not a Cyclone configuration" \
  "$bin/mcsp-plan" "$scenario" --profile "$tmp"
expect_refused "mcsp-record --tag with '<'" "--tag: a tag may hold only" \
  "$bin/mcsp-record" -o "$tmp/r.mcap" --tag 'a<b'
MCSP_IPOPT_PRINT_LEVEL=loud expect_refused "MCSP_IPOPT_PRINT_LEVEL=loud" \
  "MCSP_IPOPT_PRINT_LEVEL: 'loud' is not an integer 0..12" "$bin/mcsp-plan" "$scenario" --in-process
MCSP_IPOPT_OPTIONS_FILE=/dev/zero expect_refused "MCSP_IPOPT_OPTIONS_FILE=/dev/zero" \
  "/dev/zero: is .*, not a MCSP_IPOPT_OPTIONS_FILE file" "$bin/mcsp-plan" "$scenario" --in-process
echo "all refused"

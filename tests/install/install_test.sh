#!/usr/bin/env bash
# install_test.sh BUILD_DIR SRC_DIR: an installed mcsp, used as someone else would use it.
#
# 1. `cmake --install BUILD_DIR --prefix P` lays out bin/, lib/, include/mcsp/, share/mcsp/ and
#    the CMake package; every header installed includes only headers installed (or the
#    system's).
# 2. A project of its own (tests/install/consumer) finds it with find_package(mcsp), builds
#    against mcsp::planner and mcsp::io, and plans and validates the installed biped_flat.
# 3. The installed tree moved elsewhere still works: mcsp-plan runs its local fleet from the
#    moved bin/ with the moved profile, plans the moved scenario, and mcsp-validate accepts it.
set -u
if [ $# -ne 2 ]; then
  echo "usage: install_test.sh BUILD_DIR SRC_DIR"
  exit 2
fi
build=$(cd "$1" && pwd) || exit 2
src=$(cd "$2" && pwd) || exit 2
tmp=$(mktemp -d)
pids=()
# shellcheck source=tests/lib/processes.sh
source "$src/tests/lib/processes.sh"
cleanup() {
  stop_all
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

prefix="$tmp/prefix"
cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1 || fail "cmake --install"
for f in bin/mcsp-plan bin/mcsp-motion bin/mcsp-coordinator bin/mcsp-agent bin/mcsp-solver bin/mcsp-validate \
  bin/mcsp-check bin/mcsp-record bin/mcsp-replay bin/mcsp-surfaces bin/mcsp-fleet \
  include/mcsp/core/robot_model.h include/mcsp/coordinator/stance_planner.h \
  share/mcsp/scenarios/biped_flat.pbtxt share/mcsp/scenarios/models/hrp2like.urdf \
  share/mcsp/cyclonedds/loopback.xml share/mcsp/security/make-security.sh \
  lib/systemd/system/mcsp-solver@.service lib/systemd/system/mcsp-agent@.service; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
config=$(find "$prefix" -name mcspConfig.cmake)
[ -n "$config" ] || fail "no mcspConfig.cmake installed"
for lib in core io solver planner proto; do
  [ -n "$(find "$prefix" -name "libmcsp_$lib.a")" ] || fail "not installed: libmcsp_$lib.a"
done
# Every quoted include of an installed header names an installed header.
headers=0
while IFS= read -r h; do
  headers=$((headers + 1))
  while IFS= read -r inc; do
    [ -e "$prefix/include/mcsp/$inc" ] || fail "$h includes $inc, which is not installed"
  done < <(sed -n 's/^#include "\(.*\)"/\1/p' "$h")
done < <(find "$prefix/include/mcsp" -name '*.h')
echo "1: installed: $(find "$prefix" -type f | wc -l) files, $headers headers, package $(dirname "${config#"$prefix"/}")"

start=$SECONDS
cmake -S "$src/tests/install/consumer" -B "$tmp/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >"$tmp/consumer-configure.log" 2>&1 || fail "the consumer's configure"
cmake --build "$tmp/consumer" >"$tmp/consumer-build.log" 2>&1 || fail "the consumer's build"
"$tmp/consumer/plan_biped" >"$tmp/consumer-run.log" 2>&1 || fail "the consumer's plan"
echo "2: find_package(mcsp) project built and ran in $((SECONDS - start)) s: $(cat "$tmp/consumer-run.log")"

moved="$tmp/moved"
mv "$prefix" "$moved"
"$moved/bin/mcsp-plan" "$moved/share/mcsp/scenarios/biped_flat.pbtxt" --quiet \
  --out "$tmp/plan.pbtxt" >"$tmp/plan.log" 2>&1 || fail "the moved mcsp-plan"
grep -q "biped_flat: solved" "$tmp/plan.log" || fail "the moved mcsp-plan printed no solved line"
"$moved/bin/mcsp-validate" "$moved/share/mcsp/scenarios/biped_flat.pbtxt" "$tmp/plan.pbtxt" \
  >"$tmp/validate.log" 2>&1 || fail "mcsp-validate of the moved tree's plan"
echo "3: moved install: $(grep "biped_flat: solved" "$tmp/plan.log"); mcsp-validate: $(tail -1 "$tmp/validate.log")"
echo ok

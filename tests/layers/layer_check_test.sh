#!/usr/bin/env bash
# The layer table holds for the tree, and the check fires: a copy of the table with one upward
# include planted in a scratch tree must fail with the file, line and header named.
# Usage: layer_check_test.sh SOURCE_DIR
set -u
src=$(cd "$1" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

python3 "$src/scripts/check_layers.py" "$src" || fail "the tree breaks its layer table"

mkdir -p "$tmp/docs" "$tmp/core" "$tmp/solver" "$tmp/transport/mcap" "$tmp/coordinator" "$tmp/cli"
cp "$src/docs/architecture.md" "$tmp/docs/"
printf '#include "core/b.h"\n#include <vector>\n#include "fleet.h"\n' >"$tmp/core/a.h"
printf '#pragma once\n' >"$tmp/core/b.h"
printf '#pragma once\n' >"$tmp/solver/s.h"
python3 "$src/scripts/check_layers.py" "$tmp" >/dev/null || fail "a clean scratch tree failed"
plant() {  # plant FILE INCLUDE: that include in FILE must be named
  printf '// planted\n#include "%s"\n' "$2" >"$tmp/$1"
  out=$(python3 "$src/scripts/check_layers.py" "$tmp") && fail "$1 including $2 passed"
  grep -q "^$1:2: includes $2" <<<"$out" || fail "$1 including $2: not named in: $out"
  rm "$tmp/$1"
  echo "ok: $1 may not include $2"
}
plant core/up.h solver/s.h
plant core/up.cc tests/fuzz/wire_frame.h
plant solver/up.cc transport/messages.h
plant transport/up.h transport/mcap/reader.h
plant transport/mcap/up.cc transport/fleet_participant.h
plant coordinator/up.cc transport/recording/recorder.h
# The command-line library is for programs: no library below them parses a command line.
plant core/up.cc cli/command.h
plant solver/up.h cli/command.h
plant transport/up.cc cli/dds_options.h
plant cli/up.cc coordinator/plan_command.h
echo "layer check passed"

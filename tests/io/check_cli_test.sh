#!/usr/bin/env bash
# mcsp-check as users meet it: a sound scenario exits 0 with its summary; a typo or a wrong
# name exits 2 with file:line:col; a missing file exits 2 naming it.
set -u
check="$1"
scenario="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

out=$("$check" "$scenario" 2>&1); rc=$?
[ "$rc" -eq 0 ] || fail "sound scenario exited $rc: $out"
for want in "robots:" "surfaces:" "candidate surface pairs:" "start stance:"; do
  grep -q "$want" <<<"$out" || fail "summary lacks '$want': $out"
done

# The same folder layout, so relative URDF paths still resolve.
dir=$(cd "$(dirname "$scenario")" && pwd)
for entry in "$dir"/*; do ln -s "$entry" "$tmp/"; done
typo="$tmp/typo.pbtxt"
# Misspell the first 'body:' field.
awk '!done && /body:/ { sub(/body:/, "bdy:"); done=1 } { print }' "$scenario" > "$typo"
line=$(grep -n "bdy:" "$typo" | head -1 | cut -d: -f1)
out=$("$check" "$typo" 2>&1); rc=$?
[ "$rc" -eq 2 ] || fail "typo exited $rc, expected 2: $out"
grep -Eq "^$typo:$line:[0-9]+: .*bdy" <<<"$out" || fail "typo message lacks $typo:$line:col: $out"

wrong="$tmp/wrong_body.pbtxt"
awk '!done && /body: "/ { sub(/body: "/, "body: \"NO_SUCH_"); done=1 } { print }' "$scenario" > "$wrong"
line=$(grep -n "NO_SUCH_" "$wrong" | head -1 | cut -d: -f1)
out=$("$check" "$wrong" 2>&1); rc=$?
[ "$rc" -eq 2 ] || fail "unknown body exited $rc, expected 2: $out"
grep -Eq "^$wrong:$line:[0-9]+: surface\[[0-9]+\]\.body: unknown body 'NO_SUCH_" <<<"$out" ||
  fail "unknown body message: $out"

out=$("$check" "$tmp/absent.pbtxt" 2>&1); rc=$?
[ "$rc" -eq 2 ] || fail "missing file exited $rc"
grep -q "absent.pbtxt: cannot open" <<<"$out" || fail "missing file message: $out"

out=$("$check" 2>&1); rc=$?
[ "$rc" -eq 2 ] || fail "no argument exited $rc"
echo "ok"

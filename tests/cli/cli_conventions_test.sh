#!/usr/bin/env bash
# Every program in BIN_DIR keeps the command-line conventions of cli/command.h: -h and --help
# print the usage on stdout and exit 0; --version prints "<program> VERSION" and exits 0; a
# bogus flag exits 2 with a line naming it and a hint to --help on stderr, and nothing on
# stdout. The programs are found by listing BIN_DIR, so one added later without the
# conventions fails here.
# Usage: cli_conventions_test.sh BIN_DIR VERSION
set -u
bin="$1"
version="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# mcsp-bench-solver and mcsp-bench-search take Google Benchmark's flags (--benchmark_filter=...),
# not ours.
# mcsp-view (viewer/bin/mcsp-view.mjs, Node.js) keeps the conventions without CLI11.
exempt=" mcsp-bench-solver mcsp-bench-search "
# The programs there must be: a build that lost one would otherwise pass by testing fewer.
expected="mcsp-plan mcsp-coordinator mcsp-agent mcsp-solver mcsp-check mcsp-validate mcsp-surfaces
          mcsp-record mcsp-replay mcsp-fleet mcsp-bench-plans"
for name in $expected; do
  [ -x "$bin/$name" ] || fail "$bin/$name is missing: build it first"
done

# run NAME ARGS...: the program's exit status in $rc, its stdout and stderr in $tmp/out, $tmp/err.
# Bounded: a program that ignored the flag and started its work must not hang the test.
run() {
  local name="$1"
  shift
  timeout -k 5 30 "$bin/$name" "$@" >"$tmp/out" 2>"$tmp/err" </dev/null
  rc=$?
}

checked=0
for path in "$bin"/mcsp-*; do
  name=$(basename "$path")
  [ -x "$path" ] && [ -f "$path" ] || continue
  case "$exempt" in *" $name "*) echo "skip: $name (not a CLI11 program)"; continue ;; esac

  for flag in --help -h; do
    run "$name" "$flag"
    [ "$rc" -eq 0 ] || fail "$name $flag exited $rc, not 0: $(cat "$tmp/err")"
    head -1 "$tmp/out" | grep -q "^usage: $name" ||
      fail "$name $flag: stdout does not begin with 'usage: $name': $(head -3 "$tmp/out")"
    grep -q -- "--version" "$tmp/out" || fail "$name $flag does not list --version"
    [ ! -s "$tmp/err" ] || fail "$name $flag wrote to stderr: $(cat "$tmp/err")"
  done

  run "$name" --version
  [ "$rc" -eq 0 ] || fail "$name --version exited $rc, not 0: $(cat "$tmp/err")"
  [ "$(cat "$tmp/out")" = "$name $version" ] ||
    fail "$name --version printed '$(cat "$tmp/out")', not '$name $version'"

  run "$name" --no-such-flag
  [ "$rc" -eq 2 ] || fail "$name --no-such-flag exited $rc, not 2: $(cat "$tmp/err")"
  [ ! -s "$tmp/out" ] || fail "$name --no-such-flag wrote to stdout: $(head -3 "$tmp/out")"
  head -1 "$tmp/err" | grep -q "^$name: .*--no-such-flag" ||
    fail "$name --no-such-flag: the first line on stderr does not name the flag: $(cat "$tmp/err")"
  grep -q "$name --help" "$tmp/err" || fail "$name --no-such-flag gives no hint to --help: $(cat "$tmp/err")"
  [ "$(wc -l <"$tmp/err")" -le 2 ] || fail "$name --no-such-flag printed more than the line and the hint: $(cat "$tmp/err")"

  echo "ok: $name (--help, -h, --version $version, a bogus flag exits 2)"
  checked=$((checked + 1))
done
[ "$checked" -ge "$(wc -w <<<"$expected")" ] || fail "only $checked programs checked in $bin"
echo "all $checked programs keep the conventions"

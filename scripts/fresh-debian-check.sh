#!/usr/bin/env bash
# Proves the README's set-up on a clean Debian 12: makes a new minimal bookworm root with
# debootstrap, puts a clean clone of this commit in it, and runs there the README's run command
# (scripts/run.sh: set-up, build, plan biped_flat through the fleet) and mcsp-view --png on the
# plan. Fails on any error. Nothing from this host goes into the root but the clone and, where
# the host reaches the registries through a proxy, its proxy settings and CA bundle for npm.
#
# With --deb DIR it proves the Debian packages instead: installs DIR's mcsp_*.deb and
# mcsp-dev_*.deb (cpack -G DEB) with apt-get into the fresh root, plans and validates
# /usr/share/mcsp/scenarios/biped_flat.pbtxt with the installed programs (a local fleet), and
# builds and runs tests/install/consumer against the installed CMake package.
#
# Usage: scripts/fresh-debian-check.sh [--root DIR] [--keep] [--test] [--deb DIR] [--mirror URL]
#   --root DIR    where to make the root (default: build/fresh-debian; emptied first)
#   --keep        leave the root in place afterwards (default: removed)
#   --test        also run the README's test command (scripts/test.sh) in the root
#   --deb DIR     check the packages in DIR instead of the source set-up
#   --mirror URL  Debian mirror (default: http://deb.debian.org/debian)
# Needs root (debootstrap, chroot, mounts). Exit 0 passed, 1 a step failed, 2 bad arguments or
# missing tools.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
root_dir="$repo/build/fresh-debian"
keep=0
run_tests=0
deb_dir=""
mirror="http://deb.debian.org/debian"
while [ $# -gt 0 ]; do
  case "$1" in
    --root) root_dir="$2"; shift 2 ;;
    --keep) keep=1; shift ;;
    --test) run_tests=1; shift ;;
    --deb) deb_dir="$(cd "$2" && pwd)" || exit 2; shift 2 ;;
    --mirror) mirror="$2"; shift 2 ;;
    *) echo "fresh-debian-check: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
if [ "$(id -u)" -ne 0 ]; then
  echo "fresh-debian-check: needs root (debootstrap, chroot and mounts)" >&2
  exit 2
fi
if ! command -v debootstrap >/dev/null 2>&1; then
  echo "fresh-debian-check: installing debootstrap"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap
fi
root_dir="$(mkdir -p "$root_dir" && cd "$root_dir" && pwd)"
target="$root_dir/root"
log="$root_dir/log"
started=$SECONDS
phase() { echo "fresh-debian-check: [$((SECONDS - started)) s] $*"; }

mounted=()
unmount_all() {
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do
    umount -R "${mounted[$i]}" 2>/dev/null || umount -lR "${mounted[$i]}" 2>/dev/null || true
  done
  mounted=()
}
cleanup() {
  # Processes the checks left in the root (none should remain) would keep its mounts busy.
  if [ -d "$target/proc" ]; then
    for p in /proc/[0-9]*; do
      if [ "$(readlink "$p/root" 2>/dev/null)" = "$target" ]; then kill -KILL "${p#/proc/}" 2>/dev/null || true; fi
    done
  fi
  unmount_all
  if [ "$keep" -eq 0 ]; then rm -rf --one-file-system "$target"; fi
}
trap cleanup EXIT
fail() {
  echo "fresh-debian-check: FAILED: $*" >&2
  if [ -f "$log" ]; then echo "--- last lines of $log" >&2; tail -40 "$log" >&2; fi
  exit 1
}

# A root from an earlier run (kept, or interrupted) may still have mounts under it.
for m in $(awk -v t="$target/" 'index($2, t) == 1 {print $2}' /proc/mounts | sort -r); do
  umount -l "$m" 2>/dev/null || true
done
rm -rf --one-file-system "$target"
: >"$log"

phase "debootstrap --variant=minbase bookworm into $target"
debootstrap --variant=minbase bookworm "$target" "$mirror" >>"$log" 2>&1 || fail "debootstrap"
# The sources a Debian 12 installation has: the release, its updates and security.
cat >"$target/etc/apt/sources.list" <<EOF
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb http://deb.debian.org/debian-security bookworm-security main
EOF
# Services installed in a chroot are not started (the standard policy-rc.d of chroot builds).
printf '#!/bin/sh\nexit 101\n' >"$target/usr/sbin/policy-rc.d"
chmod +x "$target/usr/sbin/policy-rc.d"

# The host's way to the npm registry, where it has one: proxy and registry settings and the CA
# bundle npm is told to trust (a proxy that re-signs TLS needs it). Nothing else of the host's.
if command -v npm >/dev/null 2>&1; then
  npmrc="$target/root/.npmrc"
  : >"$npmrc"
  for key in registry proxy https-proxy noproxy strict-ssl; do
    value="$(npm config get "$key" 2>/dev/null || true)"
    case "$value" in "" | null | undefined) continue ;; esac
    if [ "$key" = registry ] && [ "$value" = "https://registry.npmjs.org/" ]; then continue; fi
    echo "$key=$value" >>"$npmrc"
  done
  cafile="$(npm config get cafile 2>/dev/null || true)"
  if [ -n "$cafile" ] && [ "$cafile" != null ] && [ "$cafile" != undefined ] && [ -f "$cafile" ]; then
    mkdir -p "$target/etc/ssl"
    cp "$cafile" "$target/etc/ssl/host-npm-ca.crt"
    echo "cafile=/etc/ssl/host-npm-ca.crt" >>"$npmrc"
  fi
fi
proxy_env=()
for v in http_proxy https_proxy no_proxy HTTP_PROXY HTTPS_PROXY NO_PROXY; do
  if [ -n "${!v:-}" ]; then proxy_env+=("$v=${!v}"); fi
done

if [ -n "$deb_dir" ]; then
  debs=("$deb_dir"/mcsp_*.deb "$deb_dir"/mcsp-dev_*.deb)
  for d in "${debs[@]}"; do [ -f "$d" ] || fail "no $d (cpack -G DEB in the build folder)"; done
  phase "the packages $(cd "$deb_dir" && ls mcsp_*.deb mcsp-dev_*.deb | tr '\n' ' ')into /mcsp"
  mkdir -p "$target/mcsp"
  cp "${debs[@]}" "$target/mcsp/"
  cp -r "$repo/tests/install/consumer" "$target/mcsp/consumer"
else
  phase "clean clone of $(git -C "$repo" rev-parse --short HEAD) into /mcsp"
  commit="$(git -C "$repo" rev-parse HEAD)"
  git clone --quiet --no-hardlinks "$repo" "$target/mcsp" >>"$log" 2>&1 || fail "git clone"
  git -C "$target/mcsp" checkout --quiet --detach "$commit" >>"$log" 2>&1 || fail "git checkout"
fi

bind() {
  mount "$@" || fail "mount $*"
  mounted+=("${*: -1}")
}
# The host's /dev is not bound in: debootstrap made the device nodes a build needs, and an
# `rm -rf` of the root can then never reach the host's devices.
bind -t proc proc "$target/proc"
bind -t sysfs sysfs "$target/sys"
bind -t devpts -o newinstance,ptmxmode=0666 devpts "$target/dev/pts"
bind -t tmpfs tmpfs "$target/dev/shm"
bind -t tmpfs tmpfs "$target/run"

in_root() {
  chroot "$target" /usr/bin/env -i HOME=/root TERM=dumb LANG=C.UTF-8 \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin "${proxy_env[@]}" \
    /bin/bash -c "cd /mcsp && $1" >>"$log" 2>&1
}

if [ -n "$deb_dir" ]; then
  phase "apt-get install ./mcsp_*.deb ./mcsp-dev_*.deb"
  in_root "apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
    --no-install-recommends ./mcsp_*.deb ./mcsp-dev_*.deb" || fail "apt-get install of the packages"
  phase "mcsp-plan /usr/share/mcsp/scenarios/biped_flat.pbtxt (a local fleet) and mcsp-validate"
  in_root "mcsp-plan /usr/share/mcsp/scenarios/biped_flat.pbtxt --quiet --out /tmp/plan.pbtxt \
    && mcsp-validate /usr/share/mcsp/scenarios/biped_flat.pbtxt /tmp/plan.pbtxt" ||
    fail "the installed mcsp-plan or mcsp-validate"
  grep "biped_flat: solved" "$log" | tail -1
  phase "a find_package(mcsp) project against mcsp-dev (installs a compiler first)"
  in_root "DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends g++ make \
    && cmake -S consumer -B /tmp/consumer -DCMAKE_BUILD_TYPE=Release \
    && cmake --build /tmp/consumer && /tmp/consumer/plan_biped" || fail "the consumer project"
  grep "biped_flat: solved" "$log" | tail -1
  phase "passed: the packages install on a fresh Debian 12 root, plan, validate and build; log in $log"
  exit 0
fi

phase "the README's run command: ./scripts/run.sh (set-up, build, plan biped_flat)"
in_root "./scripts/run.sh" || fail "./scripts/run.sh"
[ -s "$target/mcsp/build/plan.json" ] || fail "run.sh wrote no build/plan.json"
[ -s "$target/mcsp/build/plan.pbtxt" ] || fail "run.sh wrote no build/plan.pbtxt"

phase "mcsp-view --png on the plan"
in_root "rm -rf /tmp/fresh-view && build/bin/mcsp-view build/plan.json --png /tmp/fresh-view \
  --size 320x320 --strip /tmp/fresh-view/strip.png" || fail "mcsp-view --png"
pngs=$(find "$target/tmp/fresh-view" -name 'step_*.png' -size +1k | wc -l)
[ "$pngs" -gt 0 ] && [ -s "$target/tmp/fresh-view/strip.png" ] || fail "mcsp-view wrote no pictures"
if grep -q "EBADENGINE" "$log"; then fail "npm warned EBADENGINE"; fi

if [ "$run_tests" -eq 1 ]; then
  phase "the README's test command: ./scripts/test.sh"
  in_root "./scripts/test.sh" || fail "./scripts/test.sh"
fi

phase "passed: run command and mcsp-view ($pngs pictures) on a fresh Debian 12 root; log in $log"

#!/usr/bin/env bash
# Installs every package mcsp needs to build, test and run on a fresh Debian 12 machine, and the
# viewer's npm packages (block at the end).
# Safe to run again: apt-get skips what is already installed. Needs root (or sudo).
# --fuzz: also clang 14 and its libFuzzer and sanitizer runtimes, for scripts/fuzz.sh.
set -euo pipefail
fuzz=0
if [ "${1:-}" = "--fuzz" ]; then fuzz=1; fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config git clang-format python3
  # middleware
  cyclonedds-dev cyclonedds-tools libddsc0debian
  # DDS Security's certificates and signed documents (deploy/security/make-security.sh)
  openssl
  # math, optimisation, models, collision, files
  libeigen3-dev coinor-libipopt-dev liburdfdom-dev liburdfdom-tools libfcl-dev
  # collision meshes of URDFs (STL, COLLADA, OBJ) and their convex hulls
  libassimp-dev libqhull-dev
  # MoveIt SRDF files (the XML parser urdfdom itself uses)
  libtinyxml-dev
  # Ipopt's pkg-config link line asks for -llapack -lblas: their development files (liblapack.so,
  # libblas.so); at run time an optimised BLAS for MUMPS' dense fronts takes libblas.so.3
  liblapack-dev libblas-dev libopenblas0-serial
  libprotobuf-dev protobuf-compiler
  # command lines (CLI11), plan JSON (nlohmann/json), CRC-32 of recordings (zlib)
  libcli11-dev nlohmann-json3-dev zlib1g-dev
  # tests and benchmarks; dart-doc ships the DRC-Hubo and WAM URDFs with meshes that the
  # third-party robot tests read where Debian puts them
  googletest libgtest-dev libgmock-dev libbenchmark-dev dart-doc
  # test hosts in network namespaces
  iproute2 procps
  # systemd-analyze verify of the worker units (deploy/systemd; a minimal Debian root lacks it)
  systemd
)

if [ "$fuzz" -eq 1 ]; then PACKAGES+=(clang-14 libclang-rt-14-dev); fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -gt 0 ]; then
  echo "mcsp setup: installing ${missing[*]}"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
else
  echo "mcsp setup: all Debian packages present"
fi

# ---- viewer (viewer/, mcsp-view): Node.js + npm, Debian's Chromium and ffmpeg, npm packages ----
# Node.js may come from Debian or from NodeSource; NodeSource's nodejs bundles npm and conflicts
# with Debian's npm package, so npm is asked for only when no npm command is there.
viewer_missing=()
if ! command -v node >/dev/null 2>&1 &&
  ! dpkg-query -W -f='${Status}' nodejs 2>/dev/null | grep -q "install ok installed"; then
  viewer_missing+=(nodejs)
fi
if ! command -v npm >/dev/null 2>&1; then viewer_missing+=(npm); fi
# Debian's chromium for mcsp-view --png and the browser tests (playwright-core never downloads
# a browser of its own).
if ! dpkg-query -W -f='${Status}' chromium 2>/dev/null | grep -q "install ok installed"; then
  viewer_missing+=(chromium)
fi
# Debian's ffmpeg for mcsp-view --gif/--mp4: it puts the frames Chromium shoots together.
if ! command -v ffmpeg >/dev/null 2>&1 &&
  ! dpkg-query -W -f='${Status}' ffmpeg 2>/dev/null | grep -q "install ok installed"; then
  viewer_missing+=(ffmpeg)
fi
if [ "${#viewer_missing[@]}" -gt 0 ]; then
  echo "mcsp setup: installing ${viewer_missing[*]} for the viewer"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${viewer_missing[@]}"
fi
node_major=$(node -p 'process.versions.node.split(".")[0]')
if [ "$node_major" -lt 18 ]; then
  echo "mcsp setup: warning: node $(node --version) is older than 18, which playwright-core needs" >&2
fi
viewer_dir="$(cd "$(dirname "$0")/.." && pwd)/viewer"
# npm ci installs exactly package-lock.json; skipped when node_modules already matches it (npm
# writes node_modules/.package-lock.json on install), so a second set-up needs no registry.
# --ignore-scripts: the only install script is esbuild's, which checks the binary that its
# platform package already brings, and would try a download if that were missing.
if [ ! -f "$viewer_dir/node_modules/.package-lock.json" ] ||
  [ "$viewer_dir/package-lock.json" -nt "$viewer_dir/node_modules/.package-lock.json" ]; then
  echo "mcsp setup: npm ci in viewer/"
  (cd "$viewer_dir" && npm ci --no-audit --no-fund --ignore-scripts)
fi
(cd "$viewer_dir" && npm run --silent build)
# ---- end of viewer ----

# ---- recorder validator (tests/recorder/js): the npm packages the recorder tests read MCAP with ----
# @mcap/core, @foxglove/omgidl-parser, @foxglove/omgidl-serialization and @foxglove/cdr, pinned in
# package-lock.json. Node.js and npm come from the viewer block above. No install scripts run
# (none of these packages has one). Skipped when node_modules already matches the lock file.
recorder_js_dir="$(cd "$(dirname "$0")/.." && pwd)/tests/recorder/js"
if [ ! -f "$recorder_js_dir/node_modules/.package-lock.json" ] ||
  [ "$recorder_js_dir/package-lock.json" -nt "$recorder_js_dir/node_modules/.package-lock.json" ]; then
  echo "mcsp setup: npm ci in tests/recorder/js/"
  (cd "$recorder_js_dir" && npm ci --no-audit --no-fund --ignore-scripts)
fi
# ---- end of recorder validator ----

#!/usr/bin/env bash
# Installs every package mcsp needs to build, test and run on a fresh Debian 12 machine.
# Safe to run again: apt-get skips what is already installed. Needs root (or sudo).
set -euo pipefail

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config git clang-format python3
  # middleware
  cyclonedds-dev cyclonedds-tools libddsc0debian
  # math, optimisation, models, collision, files
  libeigen3-dev coinor-libipopt-dev liburdfdom-dev liburdfdom-tools libfcl-dev
  # an optimised BLAS for MUMPS' dense fronts (it replaces the reference libblas.so.3)
  libopenblas0-serial
  libprotobuf-dev protobuf-compiler
  # tests and benchmarks
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  # test hosts in network namespaces
  iproute2 procps
)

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

#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (if needed), builds everything and runs all tests.
# Usage: scripts/test.sh [extra ctest arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build --parallel "$(nproc)"
ctest --test-dir build --output-on-failure --timeout 900 --parallel "$(nproc)" "$@"

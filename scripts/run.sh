#!/usr/bin/env bash
# Sets up (if needed), builds and runs the main job on the bundled default scenario.
# Usage: scripts/run.sh [SCENARIO]   (default: scenarios/biped_flat.pbtxt)
# Until the planner lands this checks the scenario with mcsp-check.
set -euo pipefail
cd "$(dirname "$0")/.."
scenario="${1:-scenarios/biped_flat.pbtxt}"
./scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build --parallel "$(nproc)"
exec ./build/bin/mcsp-check "$scenario"

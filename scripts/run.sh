#!/usr/bin/env bash
# Sets up (if needed), builds and runs the main job: plan the bundled default scenario and write
# the plan next to the build (build/plan.pbtxt and build/plan.json).
# Usage: scripts/run.sh [SCENARIO]   (default: scenarios/biped_flat.pbtxt)
set -euo pipefail
cd "$(dirname "$0")/.."
scenario="${1:-scenarios/biped_flat.pbtxt}"
./scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build --parallel "$(nproc)"
./build/bin/mcsp-check "$scenario"
exec ./build/bin/mcsp-plan "$scenario" --out build/plan.pbtxt --json build/plan.json

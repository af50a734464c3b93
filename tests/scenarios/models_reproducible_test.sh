#!/usr/bin/env bash
# The committed models are exactly what the generator writes, and every one passes urdfdom's
# check_urdf.
set -u
src="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 "$src/scenarios/generate_models.py" --out "$tmp" >/dev/null || { echo "FAIL: generator"; exit 1; }
status=0
for f in "$src"/scenarios/models/*.urdf; do
  name=$(basename "$f")
  cmp -s "$f" "$tmp/$name" || { echo "FAIL: $name differs from the generator's output"; status=1; }
  check_urdf "$f" >/dev/null 2>&1 || { echo "FAIL: check_urdf $name"; check_urdf "$f"; status=1; }
done
for f in "$tmp"/*.urdf; do
  [ -f "$src/scenarios/models/$(basename "$f")" ] || { echo "FAIL: $(basename "$f") not committed"; status=1; }
done
# Scenario files written by the scenario generator.
python3 "$src/scenarios/generate_scenarios.py" --out "$tmp/scen" >/dev/null || { echo "FAIL: scenario generator"; exit 1; }
for f in "$tmp"/scen/*.pbtxt; do
  cmp -s "$f" "$src/scenarios/$(basename "$f")" || { echo "FAIL: scenarios/$(basename "$f") differs from the generator's output"; status=1; }
done
[ "$status" -eq 0 ] && echo "ok: $(ls "$src"/scenarios/models/*.urdf | wc -l) models"
exit "$status"

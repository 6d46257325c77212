#!/usr/bin/env bash
# Lockstep with a seed gives the same run: the same scenario twice, at whatever speed the machine
# manages, must give the same trajectory and commands frame by frame.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for run in a b; do
  "$root/scripts/run_scenario.sh" --world "$root/worlds/open_room.yaml" --seed 3 --duration-s 15 \
    --out "$out/$run" > "$out/$run.log" 2>&1 || { cat "$out/$run.log"; exit 1; }
done
frames=$(($(wc -l < "$out/a/timeline.csv") - 1))
[ "$frames" -ge 449 ] || { echo "FAILED: only $frames frames"; exit 1; }
cmp "$out/a/timeline.csv" "$out/b/timeline.csv" || { echo "FAILED: two runs with seed 3 differ"; diff "$out/a/timeline.csv" "$out/b/timeline.csv" | head; exit 1; }
echo "two lockstep runs with seed 3: $frames frames, identical"

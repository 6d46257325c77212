#!/usr/bin/env bash
# Lockstep with a seed gives the same run: the same scenario twice, at whatever speed the machine
# manages, must give the same trajectory and commands frame by frame; in a shipped world, and in a
# generated one with people walking and stepping in (crowd:1000), two at a time.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for world in "$root/worlds/open_room.yaml" crowd:1000; do
  name=$(basename "${world%.yaml}" | tr ':' '_')
  for run in a b; do
    "$root/scripts/run_scenario.sh" --world "$world" --seed 3 --duration-s 15 --out "$out/$name-$run" \
      > "$out/$name-$run.log" 2>&1 &
  done
  wait
  for run in a b; do [ -f "$out/$name-$run/timeline.csv" ] || { cat "$out/$name-$run.log"; exit 1; }; done
  frames=$(($(wc -l < "$out/$name-a/timeline.csv") - 1))
  [ "$frames" -ge 449 ] || { echo "FAILED: only $frames frames in $world"; exit 1; }
  cmp "$out/$name-a/timeline.csv" "$out/$name-b/timeline.csv" ||
    { echo "FAILED: two runs of $world with seed 3 differ"; diff "$out/$name-a/timeline.csv" "$out/$name-b/timeline.csv" | head; exit 1; }
  echo "two lockstep runs of $world with seed 3, side by side: $frames frames, identical"
done

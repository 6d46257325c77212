#!/usr/bin/env bash
# How much faster than real time the whole stack runs in lockstep (simulator, detector, controller,
# lcm-logger, each a process, on a private bus): 60 s scenarios in a shipped world and a generated
# office, one at a time, with where a frame's time goes (the simulator's log).
#   scripts/measure_lockstep.sh [--check]   (--check: exit 1 when a run is under 20x real time)
# A benchmark for an idle machine, like the others: a loaded one runs slower.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
check=false
[ "${1:-}" = --check ] && check=true
[ -n "${POLEGUARD_BUILD_DIR:-}" ] || "$root/scripts/build.sh" > /dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
target=20
missed=0
for world in worlds/open_room.yaml office:1000; do
  name=$(echo "$world" | tr ':/' '__')
  "$root/scripts/run_scenario.sh" --world "$world" --duration-s 60 --no-snapshots --out "$work/$name" > "$work/$name.log" 2>&1 ||
    { cat "$work/$name.log"; echo "measure_lockstep: the run in $world failed" >&2; exit 1; }
  speed=$(grep -o '([0-9.]*x real time)' "$work/$name/simulator.log" | tr -d '(x' | awk '{ print $1 }')
  frame=$(grep -o 'per frame: .*' "$work/$name/simulator.log")
  verdict=met
  awk -v s="$speed" -v t="$target" 'BEGIN { exit !(s < t) }' && { verdict=MISSED; missed=1; }
  echo "$world: ${speed}x real time ($frame): $verdict"
done
echo "target: >= ${target}x real time in lockstep: $([ "$missed" -eq 0 ] && echo met || echo MISSED)"
$check && [ "$missed" -ne 0 ] && exit 1
exit 0

#!/usr/bin/env bash
# End-to-end latency and CPU of the stack in real time: the simulator (30 Hz, the robot's side of
# P2OS), base_driver, the detector and the controller on a private bus for SECONDS (60); the latency
# of each command is measured at an lcm-logger beside base_driver, from the DEPTH frame's utime (set
# as it is published). Writes out/latency/results.txt.  Targets: p99 <= 8 ms, the stack <= 10 % of a core;
# with --check it exits 1 when either is missed.
#   scripts/measure_latency.sh [SECONDS] [--check]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/scripts/private_bus.sh" "$@"
build=${POLEGUARD_BUILD_DIR:-$root/build}
seconds=60 check=""
for arg in "$@"; do
  case "$arg" in
    --check) check=--check ;;
    *) seconds=$arg ;;
  esac
done
out=$root/out/latency
rm -rf "$out"
mkdir -p "$out"
world=$root/worlds/bridges.yaml
"$build/simulator/poleguard_simulator" --world "$world" --write-calibration "$out/plane.yaml" > /dev/null
key_dir=$(mktemp -d)
new_bus_key "$build/tools/poleguard_keygen" "$key_dir"  # this private bus's own key
pids=()
trap 'kill ${pids[*]} 2> /dev/null || true; rm -rf "$key_dir"' EXIT
"$build/simulator/poleguard_simulator" --world "$world" --mode realtime --duration-s 0 --p2os-tcp 127.0.0.1:8106 \
  > "$out/simulator.log" 2>&1 &
pids+=($!); sim=$!
sleep 0.5
"$build/base_driver/poleguard_base_driver" --tcp 127.0.0.1:8106 > "$out/base_driver.log" 2>&1 &
pids+=($!); base=$!
"$build/detector/poleguard_detector" --plane "$out/plane.yaml" > "$out/detector.log" 2>&1 &
pids+=($!); detector=$!
"$build/controller/poleguard_controller" > "$out/controller.log" 2>&1 &
pids+=($!); controller=$!
sleep 2
ticks() { awk '{ print $14 + $15 }' "/proc/$1/stat"; }
declare -A before
for p in $sim $base $detector $controller; do before[$p]=$(ticks "$p"); done
start=$(date +%s.%N)
lcm-logger -q -c 'VELOCITY_COMMAND' -f "$out/commands.lcmlog" &
logger=$!
sleep "$seconds"
kill -INT "$logger"; wait "$logger" || true
end=$(date +%s.%N)
hz=$(getconf CLK_TCK)
{
  echo "poleguard stack in real time, $seconds s, $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs))"
  "$build/tools/poleguard_latency_report" "$out/commands.lcmlog" || echo "latency target MISSED"
  total=0
  for entry in simulator:$sim base_driver:$base detector:$detector controller:$controller; do
    name=${entry%%:*} pid=${entry##*:}
    used=$(( $(ticks "$pid") - ${before[$pid]} ))
    pct=$(awk -v u="$used" -v hz="$hz" -v s="$start" -v e="$end" 'BEGIN { printf "%.1f", 100 * u / hz / (e - s) }')
    echo "cpu $name $pct % of one core"
    [ "$name" = simulator ] || total=$(awk -v t="$total" -v p="$pct" 'BEGIN { print t + p }')
  done
  echo "cpu stack without the simulator (base_driver + detector + controller) $total % of one core" \
    "(target <= 10 %: $(awk -v t="$total" 'BEGIN { print (t <= 10 ? "met" : "MISSED") }'))"
} | tee "$out/results.txt"
if [ -n "$check" ]; then
  "$build/tools/poleguard_latency_report" "$out/commands.lcmlog" --check > /dev/null || { echo "FAILED: p99 latency over 8 ms"; exit 1; }
  grep -q "(target <= 10 %: met)" "$out/results.txt" || { echo "FAILED: the stack over 10 % of a core"; exit 1; }
fi

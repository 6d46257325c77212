#!/usr/bin/env bash
# The simulated robot driven through P2OS: the simulator is the robot's side of the link (the
# emulated Pioneer), base_driver connects to it over loopback TCP, and VELOCITY_COMMAND reaches the
# wheels through base_driver, on a private LCM bus, in real time.
#   simulator_p2os_system_test.sh SIMULATOR BASE_DRIVER SEND_VELOCITY REPORT WORLD
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
simulator=$1 base_driver=$2 send_velocity=$3 report=$4 world=$5

start_logger "$work/run.lcmlog"
"$simulator" --world "$world" --mode realtime --duration-s 6 --p2os-tcp 127.0.0.1:8102 > "$work/simulator.log" 2>&1 &
simulator_pid=$!
sleep 0.5
"$base_driver" --tcp 127.0.0.1:8102 > "$work/base_driver.log" 2>&1 &
base_pid=$!
sleep 1.0
# 0.3 m/s for 2 s, then nothing: base_driver stops the robot 200 ms after the last command.
"$send_velocity" --linear 0.3 --duration 2 --rate 20
wait "$simulator_pid" || { cat "$work/simulator.log"; fail "the simulator exited with an error"; }
stop_process "$base_pid" base_driver
stop_logger
cat "$work/simulator.log"
grep -q "P2OS client connected" "$work/simulator.log" || fail "base_driver never connected"
# The emulated Pioneer accelerates at 0.3 m/s^2: about 0.15 m to reach 0.3 m/s, then 0.3 m/s.
"$report" --world "$world" --log "$work/run.lcmlog" --output-dir "$work/report" --require-no-collisions \
  --min-distance-m 0.35 || fail "the robot did not drive as commanded"
last_speed=$(tail -n 1 "$work/report/timeline.csv" | cut -d, -f6)
awk -v v="$last_speed" 'BEGIN { exit !(v < 0.01) }' || fail "the robot still moves ($last_speed m/s) after the commands stopped"
distance=$(grep distance "$work/report/summary.txt" | awk '{print $2}')
awk -v d="$distance" 'BEGIN { exit !(d < 0.8) }' || fail "the robot went $distance m, more than 2 s at 0.3 m/s allow"
echo "simulator over P2OS with base_driver: $distance m travelled, at rest at the end"

# A world with NaN or Inf anywhere stops the simulator at start with the key named (it once ran:
# x = nan, clearance 1e6, no collision, a test that passed on nothing).
sed 's/^robot_start: .*$/robot_start: [.nan, 0.0, 0.0]/' "$world" > "$work/nan_world.yaml"
grep -q "^robot_start: \[.nan" "$work/nan_world.yaml" || fail "the world has no robot_start to spoil"
status=0
"$simulator" --world "$work/nan_world.yaml" --mode realtime --duration-s 1 > "$work/nan_world.log" 2>&1 || status=$?
cat "$work/nan_world.log"
[ "$status" -eq 2 ] || fail "the simulator ran a world with NaN (exit $status)"
grep -q "key 'robot_start' must hold finite numbers" "$work/nan_world.log" || fail "the NaN world's error does not name the key"
echo "a world with NaN is refused, naming the key"

#!/usr/bin/env bash
# Bad input on every channel (DEPTH, GROUND_PLANE, OBSTACLE_GRID, DEPTH_VALIDITY, VELOCITY_COMMAND,
# BASE_STATE, SIM_TRUTH, PROCESS_STATUS) at 500 messages a second, in real time, with the whole stack
# as on the robot: the simulator behind P2OS, base_driver, detector, controller and the viewer under
# poleguard_launch. No process crashes (launch restarts none), every listener counts its rejects in
# PROCESS_STATUS (the simulator, behind P2OS, listens to none of it), and the robot keeps behaving:
# no collision, and it drives. Forged commands (unsigned: NaN, 1e6 m/s, any utime) never reach the
# wheels: the robot's top speed stays the controller's 0.2 m/s.
#   bad_input_realtime_test.sh BUILD_DIR
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
build=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
world=$root/worlds/bridges.yaml
seconds=20
write_stack_launch "$build" "$world" 8111 1.0 "SIM_TRUTH|VELOCITY_COMMAND|PROCESS_STATUS"
cat >> "$work/launch.yaml" <<YAML
  - {name: viewer, command: [$build/viewer/poleguard_viewer, --headless, --snapshot-dir, $work/viewer, --every-s, "5"]}
  - {name: bad_input, command: [$build/tools/poleguard_bad_input, --rate, "500", --duration, "3600"]}
YAML
"$build/launch/poleguard_launch" "$work/launch.yaml" > "$work/launch.log" 2>&1 &
launch_pid=$!
sleep "$seconds"
stop_launch_unrestarted "$launch_pid"  # no process crashed under bad input
grep -E "sent bad messages" "$work/logs/bad_input.log" || fail "poleguard_bad_input sent nothing"
"$build/tests/poleguard_check_status" "$work/bus.lcmlog" detector controller base_driver viewer ||
  fail "a process did not count the bad messages it rejected"
# 0.4 x 0.2 m/s x the time after start-up (a few seconds); the top speed is the controller's.
"$build/tools/poleguard_scenario_report" --world "$world" --log "$work/bus.lcmlog" --output-dir "$work/report" \
  --require-no-collisions --min-distance-m 1.2 ||
  { tail -n 5 "$work"/logs/*.log; fail "the robot did not keep behaving under bad input"; }
top=$(awk -F, 'NR > 1 && ($6 > m || $6 < -m) { m = ($6 < 0 ? -$6 : $6) } END { print m + 0 }' "$work/report/timeline.csv")
awk -v t="$top" 'BEGIN { exit !(t <= 0.2 + 1e-6) }' || fail "the robot reached $top m/s: a forged command was acted on"
echo "bad input in real time: no crash, every process counted its rejects, the robot drove (top speed $top m/s) and touched nothing"

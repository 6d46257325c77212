#!/usr/bin/env bash
# Nobody without the bus key drives the robot. The stack as on the robot (simulator behind P2OS,
# base_driver, detector, controller) under poleguard_launch, in real time, a crate 2.5 m ahead, while
# others publish VELOCITY_COMMAND: unsigned at 5 Hz with utime INT64_MAX (once taken as "the newest",
# it locked the controller out and the robot hit the crate at 0.4 m/s), 0.8 m/s at 20 Hz signed with
# a key of its own, and the controller's own commands recorded and played back. Every one of them is
# refused and counted by base_driver (exactly as many as were sent), the controller's commands still
# drive the robot, it never goes faster than the controller's 0.2 m/s, and it touches nothing.
#   forged_commands_test.sh BUILD_DIR
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
build=$1
world=$(cd "$(dirname "$0")/../fixtures" && pwd)/crate_ahead.yaml
write_stack_launch "$build" "$world" 8112 1.0 "SIM_TRUTH|VELOCITY_COMMAND|PROCESS_STATUS"
# The forgers start once base_driver listens (2 s on), so that all they send is counted.
cat >> "$work/launch.yaml" <<YAML
  - {name: forger_newest, restart: false, command: [sh, -c, "sleep 2 && exec $build/tools/poleguard_send_velocity --sign none
     --fixed-utime 9223372036854775807 --linear 0.4 --rate 5 --duration 3600"]}
  - {name: forger_fast, restart: false, command: [sh, -c, "sleep 2 && exec $build/tools/poleguard_send_velocity --sign own-key
     --linear 0.8 --rate 20 --duration 3600"]}
YAML
"$build/launch/poleguard_launch" "$work/launch.yaml" > "$work/launch.log" 2>&1 &
launch_pid=$!
sleep 8
# Two seconds of the controller's signed commands, recorded, then played back onto the bus.
lcm-logger -q -c VELOCITY_COMMAND -f "$work/captured.lcmlog" &
capture_pid=$!
sleep 2
kill -INT "$capture_pid"
wait "$capture_pid" || true
lcm-logplayer "$work/captured.lcmlog" > /dev/null
sleep 8
# The forgers first, then a status report later the stack: what they sent is all counted by then.
for forger in forger_newest forger_fast; do kill -TERM "$(pid_of "$forger")"; done
sleep 1.5
stop_launch_unrestarted "$launch_pid"
newest=$(grep -o "sent [0-9]*" "$work/logs/forger_newest.log" | grep -o "[0-9]*")
fast=$(grep -o "sent [0-9]*" "$work/logs/forger_fast.log" | grep -o "[0-9]*")
# The captured log holds forgers' commands too (they are on the bus): all of it is replayed.
replayed=$("$build/tests/poleguard_check_replay_timing" "$work/captured.lcmlog" "$work/captured.lcmlog" VELOCITY_COMMAND \
  VELOCITY_COMMAND 0 any | grep -o '^[0-9]*')
echo "forged: $newest unsigned with utime INT64_MAX, $fast signed with another key, $replayed played back"
[ "$newest" -gt 50 ] && [ "$fast" -gt 200 ] && [ "$replayed" -gt 40 ] || fail "the forgers sent too little"
"$build/tests/poleguard_check_status" "$work/bus.lcmlog" "base_driver.rejected == $((newest + fast + replayed))" \
  "base_driver.dropped < 100" || fail "base_driver did not refuse and count every forged command, or dropped the controller's"
"$build/tools/poleguard_scenario_report" --world "$world" --log "$work/bus.lcmlog" --output-dir "$work/report" \
  --require-no-collisions --min-distance-m 1.5 || fail "the robot touched something or did not drive"
top=$(awk -F, 'NR > 1 && ($6 > m || $6 < -m) { m = ($6 < 0 ? -$6 : $6) } END { print m + 0 }' "$work/report/timeline.csv")
awk -v t="$top" 'BEGIN { exit !(t <= 0.2 + 1e-6) }' || fail "the robot reached $top m/s: a forged command was acted on"
echo "forged commands: all $((newest + fast + replayed)) refused and counted, top speed $top m/s, no collision"

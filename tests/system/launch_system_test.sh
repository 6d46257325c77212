#!/usr/bin/env bash
# poleguard_launch with the simulated stack on a private bus: everything starts from one config, a
# controller killed with SIGKILL is started again and commands resume, and SIGINT stops every
# process cleanly (exit 0, no process left).
#   launch_system_test.sh BUILD_DIR
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
build=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
write_stack_launch "$build" "$root/worlds/bridges.yaml" 8105 1.5 "SIM_TRUTH|VELOCITY_COMMAND|BASE_STATE"
"$build/launch/poleguard_launch" "$work/launch.yaml" > "$work/launch.log" 2>&1 &
launch_pid=$!
# Timed from the launch log, not from the start: a sanitized build on a busy machine starts slower.
# The robot is driving 3 s after the controller started, and again 4 s after its restart.
wait_for_launch_line "controller started (pid" || { cat "$work/launch.log"; fail "the controller never started"; }
sleep 3
kill -KILL "$(pid_of controller)"
wait_for_launch_line "controller started (pid [0-9]*, again)" || { cat "$work/launch.log"; fail "the controller was not restarted"; }
sleep 4
kill -INT "$launch_pid"
status=0
wait "$launch_pid" || status=$?
cat "$work/launch.log"
[ "$status" -eq 0 ] || fail "poleguard_launch exited with $status"
grep -q "controller was killed by Killed; restarting" "$work/launch.log" || fail "the crash was not noticed"
grep -q "controller started (pid [0-9]*, again)" "$work/launch.log" || fail "the controller was not restarted"
for pid in $(grep -o 'started (pid [0-9]*' "$work/launch.log" | grep -o '[0-9]*$'); do
  kill -0 "$pid" 2> /dev/null && fail "process $pid is still running after the stop"
done
[ -s "$work/logs/simulator.log" ] && [ -s "$work/logs/controller.log" ] || fail "the processes' logs are missing"
# Commands after the restart: the recording's last VELOCITY_COMMANDs carry recent frames.
commands=$("$build/tests/poleguard_check_replay_timing" "$work/bus.lcmlog" "$work/bus.lcmlog" VELOCITY_COMMAND \
  VELOCITY_COMMAND 0 any | grep -o '^[0-9]*')
# At 30 Hz for the 3 s before the kill and the 4 s after the restart: a loaded machine or a sanitized
# build runs the stack slower, so ask for the 1.5 s that any run has at least.
[ "$commands" -gt 45 ] || fail "only $commands commands recorded in about 7 s"
# The base stopped while the controller was down (base_driver's stale-command stop), and drove on.
"$build/tools/poleguard_scenario_report" --world "$root/worlds/bridges.yaml" --log "$work/bus.lcmlog" \
  --output-dir "$work/report" > /dev/null
awk -F, 'NR > 1 { v = $6 + 0
  if (phase == 0 && v > 0.1) phase = 1
  else if (phase == 1 && v < 0.005) { rest++; if (rest >= 10) phase = 2 }
  else if (phase == 1) rest = 0
  else if (phase == 2 && v > 0.1) phase = 3 }
  END { exit phase == 3 ? 0 : 1 }' "$work/report/timeline.csv" ||
  fail "the robot did not come to rest while the controller was down, or did not drive on"
echo "launch: controller restarted after SIGKILL (the robot at rest meanwhile, then driving on), $commands commands, all stopped on SIGINT"

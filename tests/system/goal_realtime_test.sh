#!/usr/bin/env bash
# Goal mode in real time (issue 17): the stack under poleguard_launch (simulator over P2OS in
# guard_clear's hall, base_driver, detector, the controller in goal mode) on a private bus. Before a
# goal the robot rests; poleguard_send_goal sends one 2 m ahead and 0.5 m left and follows
# GOAL_STATUS: it must end reached (exit 0) within 40 s, its lines saying how it went.
#   goal_realtime_test.sh BUILD_DIR
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
build=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
write_stack_launch "$build" "$root/worlds/guard_clear.yaml" 8121 1.0 "SIM_TRUTH|VELOCITY_COMMAND|GOAL|GOAL_STATUS"
launch_controller_in_mode goal
sleep 4
status=0
"$build/tools/poleguard_send_goal" --x 2.0 --y 0.5 --wait 40 > "$work/goal.log" 2>&1 || status=$?
kill -INT "$launch_pid"
wait "$launch_pid" || { cat "$work/launch.log"; fail "poleguard_launch exited with an error"; }
cat "$work/goal.log"
[ "$status" -eq 0 ] || fail "the goal was not reached (poleguard_send_goal exited $status)"
grep -q "^active, " "$work/goal.log" || fail "GOAL_STATUS never said the goal was active"
grep -q "^reached, .*reached in [0-9]* s" "$work/goal.log" || fail "GOAL_STATUS never said it was reached"
echo "goal test: reached in real time, GOAL_STATUS followed to the end"

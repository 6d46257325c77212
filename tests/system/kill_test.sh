#!/usr/bin/env bash
# Faults in real time: the stack under poleguard_launch (simulator over P2OS, base_driver, detector,
# controller) on a private bus; the detector, the controller and base_driver are each killed with
# SIGKILL while the robot drives. The robot must come to rest within 300 ms plus what its
# deceleration needs (detector, controller: a zero command from the controller's stale check or
# base_driver's stale stop), or within the emulated Pioneer's 2 s watchdog (base_driver); restarted
# 3 s later, the stack must drive on. Timing from SIM_TRUTH's wall-clock utime.
#   kill_test.sh BUILD_DIR
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
build=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
world=$root/worlds/bridges.yaml
write_stack_launch "$build" "$world" 8107 3.0 "SIM_TRUTH|VELOCITY_COMMAND"
"$build/launch/poleguard_launch" "$work/launch.yaml" > "$work/launch.log" 2>&1 &
launch_pid=$!
now_us() { date +%s%6N; }
sleep 7
kills=()
for victim in detector controller base_driver; do
  kills+=("$victim:$(now_us)")
  kill -KILL "$(pid_of "$victim")"
  sleep 6.5  # 3 s to the restart, then driving on
done
kill -INT "$launch_pid"
wait "$launch_pid" || fail "poleguard_launch exited with an error"
cat "$work/launch.log"
for entry in "${kills[@]}"; do
  victim=${entry%%:*} at=${entry##*:}
  allowed=0.75   # 0.3 s to a zero command, 0.4 s braking from 0.2 m/s at the emulator's 0.6 m/s^2, a frame
  zero_within=0.3
  # The Pioneer's 2 s watchdog, then braking; no zero command reaches it (there is no base_driver).
  [ "$victim" = base_driver ] && allowed=2.5 && zero_within=""
  "$build/tests/poleguard_check_fault_stop" "$work/bus.lcmlog" "$at" "$allowed" 6.5 $zero_within ||
    fail "after killing $victim the robot did not stop within $allowed s, or did not drive on"
done
echo "kill test: the robot stopped after each kill and drove on after each restart"

#!/usr/bin/env bash
# Faults in real time: the stack under poleguard_launch (simulator over P2OS, base_driver, detector,
# controller) on a private bus; the detector, the controller and base_driver are each killed with
# SIGKILL while the robot drives. The robot must come to rest within 300 ms plus what its
# deceleration needs (detector, controller: a zero command from the controller's stale check or
# base_driver's stale stop), or within the emulated Pioneer's 2 s watchdog (base_driver); restarted
# 3 s later, the stack must drive on. Timing from SIM_TRUTH's wall-clock utime.
# With --freeze each is frozen with SIGSTOP instead (it once went unnoticed): it sends no
# PROCESS_STATUS, poleguard_launch takes it as hung after 3 s, kills it and starts it again 1 s
# later; the robot stops meanwhile by the same paths.
#   kill_test.sh BUILD_DIR [--freeze]
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
build=$1
freeze=${2:-}
root=$(cd "$(dirname "$0")/../.." && pwd)
world=$root/worlds/bridges.yaml
if [ "$freeze" = --freeze ]; then
  signal=STOP delay=1.0 pause=9.5 drive_on=9.5 port=8117
else
  signal=KILL delay=3.0 pause=6.5 drive_on=6.5 port=8107
fi
write_stack_launch "$build" "$world" "$port" "$delay" "SIM_TRUTH|VELOCITY_COMMAND"
"$build/launch/poleguard_launch" "$work/launch.yaml" > "$work/launch.log" 2>&1 &
launch_pid=$!
now_us() { date +%s%6N; }
sleep 7
kills=()
for victim in detector controller base_driver; do
  kills+=("$victim:$(now_us)")
  kill -"$signal" "$(pid_of "$victim")"
  sleep "$pause"  # to the restart, then driving on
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
  "$build/tests/poleguard_check_fault_stop" "$work/bus.lcmlog" "$at" "$allowed" "$drive_on" $zero_within ||
    fail "after the $signal of $victim the robot did not stop within $allowed s, or did not drive on"
  if [ "$freeze" = --freeze ]; then
    grep -q "$victim sent no PROCESS_STATUS for [0-9.]* s: hung; killing it" "$work/launch.log" ||
      fail "the frozen $victim was not taken as hung"
    grep -q "$victim started (pid [0-9]*, again)" "$work/launch.log" || fail "the frozen $victim was not restarted"
  fi
done
echo "kill test ($signal): the robot stopped after each fault and drove on after each restart"

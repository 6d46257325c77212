#!/usr/bin/env bash
# Shared control in real time (issue 17): the stack under poleguard_launch (simulator over P2OS,
# base_driver, detector, the controller in guard mode) on a private bus, and poleguard_teleop fed
# keys on a pipe: four presses of w ask 0.2 m/s. The robot holds still before anyone asks, then
# drives as asked; teleop is killed (SIGKILL: no last word) and the robot must get a zero command
# within 300 ms (the request lapses 0.15 s after teleop's last) and come to rest after braking,
# and stay there. Then a joystick (a FIFO of js_event records): the robot drives only while the
# dead-man button is held, and stops in the same time once it is released. Timing from SIM_TRUTH's
# wall-clock utime.
#   teleop_dies_test.sh BUILD_DIR
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
build=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
write_stack_launch "$build" "$root/worlds/guard_wall.yaml" 8119 1.0 "SIM_TRUTH|VELOCITY_COMMAND|VELOCITY_REQUEST"
launch_controller_in_mode guard
sleep 4
asked_from=$(date +%s%6N)
# Keys on a pipe that this script holds open: teleop reads them as a terminal's.
mkfifo "$work/keys"
"$build/teleop/poleguard_teleop" < "$work/keys" > "$work/teleop.log" 2>&1 &
teleop_pid=$!
exec 3> "$work/keys"
printf 'wwww' >&3
sleep 4
killed_at=$(date +%s%6N)
kill -KILL "$teleop_pid"
exec 3>&-
sleep 3
# A joystick (a FIFO carrying js_event records: u32 time, s16 value, u8 type, u8 number): the stick
# full forward moves nothing until the dead-man (button 4) is held; released, the robot stops.
mkfifo "$work/js0"
"$build/teleop/poleguard_teleop" --joystick "$work/js0" > "$work/joystick.log" 2>&1 &
joystick_pid=$!
exec 4> "$work/js0"
printf '\x00\x00\x00\x00\x01\x80\x02\x01' >&4   # axis 1 at -32767: full forward
sleep 1
printf '\x00\x00\x00\x00\x01\x00\x01\x04' >&4   # button 4 pressed
sleep 3
released_at=$(date +%s%6N)
printf '\x00\x00\x00\x00\x00\x00\x01\x04' >&4   # button 4 released
sleep 2
kill -TERM "$joystick_pid"
wait "$joystick_pid" || fail "the joystick's teleop did not stop cleanly"
exec 4>&-
kill -INT "$launch_pid"
wait "$launch_pid" || { cat "$work/launch.log"; fail "poleguard_launch exited with an error"; }
cat "$work/teleop.log" | tail -n 5
grep -q "as requested: request of teleop" "$work/teleop.log" || fail "teleop's verdict line never showed its request followed"
grep -q "command +0.20 m/s" "$work/teleop.log" || fail "the robot was never commanded the 0.2 m/s asked"
# At rest, and not moving again until the joystick's dead-man was held (4 s after the kill).
"$build/tests/poleguard_check_fault_stop" "$work/bus.lcmlog" "$killed_at" 0.75 8 0.3 | tee "$work/killed.txt" ||
  fail "after teleop was killed the robot did not stop in time"
again_ms=$(sed -n 's/.*moving again \([0-9]*\) ms after.*/\1/p' "$work/killed.txt")
[ -n "$again_ms" ] && [ "$again_ms" -ge 3900 ] || fail "the robot moved again ${again_ms:-?} ms after teleop was killed, before the joystick asked"
grep -q "dead-man released: held at rest" "$work/joystick.log" || fail "the joystick's line never said the dead-man was released"
grep -q "command +0.20 m/s +0.00 rad/s | as requested: request of teleop" "$work/joystick.log" ||
  fail "the joystick held forward did not drive the robot at the 0.2 m/s asked"
"$build/tests/poleguard_check_fault_stop" "$work/bus.lcmlog" "$released_at" 0.75 0 0.3 ||
  fail "after the dead-man was released the robot did not stop in time, or moved again"
echo "teleop test: driven as asked, at rest after teleop died (requests from $asked_from, killed at $killed_at)," \
  "and after the joystick's dead-man was released"

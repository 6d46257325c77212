#!/usr/bin/env bash
# A stuck camera: the stack as on the robot under poleguard_launch in real time, a crate 2.5 m ahead;
# from 5 s on the simulator's DEPTH repeats the last frame's pixels with new seq and utime (as a hung
# driver or USB stack may). It once drove on this picture of open floor into the crate. The detector
# refuses the repeats (and a replayed log's frames, whose utime lies before the live ones'), the
# controller's stale check sends a zero command, the robot is at rest within 0.75 s and stays so.
#   stuck_camera_test.sh BUILD_DIR FIXTURES
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
build=$1 fixtures=$2
world=$(cd "$(dirname "$0")/../fixtures" && pwd)/crate_ahead.yaml
write_stack_launch "$build" "$world" 8115 1.0 "SIM_TRUTH|VELOCITY_COMMAND|PROCESS_STATUS" --freeze-depth-after-s 5
"$build/launch/poleguard_launch" "$work/launch.yaml" > "$work/launch.log" 2>&1 &
launch_pid=$!
sleep 3
# Frames from a log, captured long ago, onto the live bus: not after the newest frame, refused.
lcm-logplayer "$fixtures/detector_replay_input.lcmlog" > /dev/null
sleep 12
stop_launch_unrestarted "$launch_pid"
frozen_at=$(grep -o "DEPTH frozen from frame [0-9]* on (wall clock [0-9]*" "$work/logs/simulator.log" | grep -o "[0-9]*$")
[ -n "$frozen_at" ] || fail "the simulator did not freeze its DEPTH"
tail -n 3 "$work/logs/detector.log"
"$build/tests/poleguard_check_fault_stop" "$work/bus.lcmlog" "$frozen_at" 0.75 0 0.3 ||
  fail "the robot did not stop within 0.75 s of the camera sticking, or moved again"
# The detector dropped the repeats (30 a second for about 9 s) and the log's 24 old frames.
"$build/tests/poleguard_check_status" "$work/bus.lcmlog" "detector.dropped >= 200" || fail "the detector did not drop them"
grep -q "repeat the previous frame" "$work/logs/detector.log" || fail "no reason given for the stuck camera"
grep -q "is not after the newest frame" "$work/logs/detector.log" || fail "the log's old frames were not refused"
"$build/tools/poleguard_scenario_report" --world "$world" --log "$work/bus.lcmlog" --output-dir "$work/report" \
  --require-no-collisions || fail "the robot touched the crate"
echo "stuck camera: the robot stopped and stayed at rest, no collision"

#!/usr/bin/env bash
# logplayer on a private LCM bus, recorded by lcm-logger: its timing against the log's clock at
# speeds 1 and 2, a time window, a channel filter with a rename, and lockstep with the detector.
#   logplayer_system_test.sh LOGPLAYER CHECK_TIMING DETECTOR FIXTURES
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
logplayer=$1 check=$2 detector=$3 fixtures=$4
log=$fixtures/detector_replay_input.lcmlog   # 26 DEPTH messages (2 malformed) and a GROUND_PLANE

for speed in 1 2; do
  start_logger "$work/speed$speed.lcmlog"
  sleep 0.2
  "$logplayer" -q --speed "$speed" "$log"
  stop_logger
  "$check" "$log" "$work/speed$speed.lcmlog" DEPTH DEPTH "$speed" 26 || fail "timing at speed $speed"
done
# The check sees the clock: the replay at speed 1 is not one at speed 2, nor the other way round.
! "$check" "$log" "$work/speed1.lcmlog" DEPTH DEPTH 2 26 || fail "the check took speed 1 for speed 2"
! "$check" "$log" "$work/speed2.lcmlog" DEPTH DEPTH 1 26 || fail "the check took speed 2 for speed 1"

# The window from 0.3 s, DEPTH only, published as DEPTH_REPLAY: the log's DEPTH messages from then on.
start_logger "$work/window.lcmlog"
sleep 0.2
"$logplayer" -q --start 0.3 --channels DEPTH --rename DEPTH=DEPTH_REPLAY "$log"
stop_logger
"$check" "$log" "$work/window.lcmlog" DEPTH DEPTH 0 0 || fail "DEPTH was published under its own name"
"$check" "$log" "$work/window.lcmlog" GROUND_PLANE GROUND_PLANE 0 0 || fail "the filter let GROUND_PLANE through"
"$check" "$log" "$work/window.lcmlog" DEPTH DEPTH_REPLAY 0 17 || fail "the window: 17 DEPTH from 0.3 s on"

# Twice through the log; then step by step with three Enters: GROUND_PLANE and 3 DEPTH go out.
start_logger "$work/loop.lcmlog"
sleep 0.2
"$logplayer" -q --speed 4 --loop 2 "$log"
printf '\n\n\n' | "$logplayer" -q --step --rename DEPTH=DEPTH_STEP "$log" > "$work/step.log" 2>&1
stop_logger
"$check" "$log" "$work/loop.lcmlog" DEPTH DEPTH 0 52 || fail "--loop 2: not every DEPTH twice"
# GROUND_PLANE: twice by the loop, once more by the stepped run (only DEPTH waits for Enter).
"$check" "$log" "$work/loop.lcmlog" GROUND_PLANE GROUND_PLANE 0 3 || fail "GROUND_PLANE: twice looped and once stepped"
"$check" "$log" "$work/loop.lcmlog" DEPTH DEPTH_STEP 0 3 || fail "--step: three Enters, three frames"

# Lockstep with the detector: every well-formed frame is answered before the next goes out.
"$detector" --plane "$fixtures/detector_replay_plane.yaml" > "$work/detector.log" 2>&1 &
detector_pid=$!
sleep 0.5
start_logger "$work/lockstep.lcmlog"
sleep 0.2
"$logplayer" -q --lockstep --lockstep-timeout-s 1 "$log" > "$work/logplayer.log" 2>&1
stop_logger
stop_process "$detector_pid" detector
cat "$work/logplayer.log"
grep -q "sent 27 messages" "$work/logplayer.log" || fail "lockstep did not send the whole log"
# (The fixture's two malformed frames carry the utime of a good one, which answers for them.)
grep -q ", 0 frames unanswered" "$work/logplayer.log" || fail "lockstep: a frame went unanswered"
"$check" "$log" "$work/lockstep.lcmlog" DEPTH DEPTH_VALIDITY 0 24 || fail "lockstep: not every frame answered"
echo "logplayer system test: passed"

#!/usr/bin/env bash
# Replays a recording into a detector and a controller, as a user checks a change against a run:
#  - the recording: a lockstep simulated run (open room, 8 s, 20 % of DEPTH lost), DEPTH recorded;
#  - poleguard_logplayer --lockstep into a detector and a controller with --clock message, twice:
#    the same commands both times (with the wall clock they were not reproducible);
#  - the detector counts the frames that never arrived (DEPTH's seq gaps) as lost, as many as the
#    recording lacks (poleguard_log_summary's SEQ_MISSING);
#  - --lockstep with nobody answering says so instead of waiting silently.
#   replay_lockstep_test.sh BUILD_DIR
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
build=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
world=$root/worlds/open_room.yaml
"$build/simulator/poleguard_simulator" --world "$world" --write-calibration "$work/plane.yaml" > /dev/null

echo "--- the recording"
start_logger "$work/run.lcmlog" "DEPTH"
"$build/detector/poleguard_detector" --plane "$work/plane.yaml" > "$work/detector_run.log" 2>&1 &
detector_pid=$!
"$build/controller/poleguard_controller" --clock message > "$work/controller_run.log" 2>&1 &
controller_pid=$!
sleep 0.5
"$build/simulator/poleguard_simulator" --world "$world" --mode lockstep --duration-s 8 --drop-depth 0.2 --compress-depth \
  > "$work/simulator.log" 2>&1 || { cat "$work/simulator.log"; fail "the recorded run failed"; }
stop_logger
stop_process "$controller_pid" controller
stop_process "$detector_pid" detector
"$build/tools/poleguard_log_summary" "$work/run.lcmlog" > "$work/summary.txt"
frames=$(awk '$1 == "DEPTH" { print $3 }' "$work/summary.txt")
missing=$(awk '$1 == "DEPTH" { print $6 }' "$work/summary.txt")
[ "${frames:-0}" -gt 150 ] && [ "${missing:-0}" -gt 20 ] || { cat "$work/summary.txt"; fail "the recording: ${frames:-no} DEPTH, ${missing:-no} missing"; }

replay() {  # NAME: the recording replayed in lockstep; VELOCITY_COMMAND into $work/NAME.lcmlog
  start_logger "$work/$1.lcmlog" "VELOCITY_COMMAND"
  "$build/detector/poleguard_detector" --plane "$work/plane.yaml" > "$work/detector_$1.log" 2>&1 &
  local detector=$!
  "$build/controller/poleguard_controller" --clock message > "$work/controller_$1.log" 2>&1 &
  local controller=$!
  sleep 0.5
  "$build/logplayer/poleguard_logplayer" -q --lockstep --lockstep-timeout-s 2 "$work/run.lcmlog" > "$work/logplayer_$1.log" 2>&1 ||
    { cat "$work/logplayer_$1.log"; fail "the replay $1 failed"; }
  sleep 0.3
  stop_process "$controller" controller
  stop_process "$detector" detector "$work/detector_$1.log"
  stop_logger
  # What the controller decided, frame by frame (not the signature's session and time).
  "$build/tools/poleguard_log_summary" "$work/$1.lcmlog" --csv VELOCITY_COMMAND | tail -n +2 | cut -d, -f2-6 > "$work/$1.csv"
}
echo "--- two replays, --clock message"
replay first
replay second
commands=$(wc -l < "$work/first.csv")
[ "$commands" -gt $((frames - 5)) ] || fail "the replay gave $commands commands for $frames frames"
cmp -s "$work/first.csv" "$work/second.csv" ||
  { diff "$work/first.csv" "$work/second.csv" | head; fail "two replays gave different commands"; }
grep -q ", 0 frames unanswered" "$work/logplayer_first.log" || { cat "$work/logplayer_first.log"; fail "a frame went unanswered"; }
grep -q "lost $missing ($missing DEPTH frames that never arrived" "$work/detector_first.log" ||
  fail "the detector did not count the recording's $missing missing frames as lost"

echo "--- --lockstep with nobody answering"
status=0
timeout 30 "$build/logplayer/poleguard_logplayer" -q --lockstep --lockstep-timeout-s 0.2 --end 0.05 "$work/run.lcmlog" \
  > "$work/alone.log" 2>&1 || status=$?
cat "$work/alone.log"
[ "$status" -eq 0 ] || fail "the lonely replay exited with $status"
grep -q "no DEPTH_VALIDITY answered the DEPTH of utime [0-9]* within 0.2 s: is a detector listening?" "$work/alone.log" ||
  fail "waiting for an answer nobody gives was not said"
echo "replay: $frames frames ($missing lost in the recording, counted so), $commands commands the same in two lockstep replays"

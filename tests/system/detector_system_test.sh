#!/usr/bin/env bash
# The detector as a real process on a real LCM bus in a private network namespace: lcm-logplayer
# plays the replay fixture, lcm-logger records the bus, and the recording is checked against the
# expected outputs (and the detector's PROCESS_STATUS for the two malformed frames it must reject).
set -euo pipefail
detector=$1
checker=$2
fixtures=$3
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../scripts/private_bus.sh" "$@"
source "$here/lib.sh"

start_logger "$work/recorded.lcmlog"
"$detector" --plane "$fixtures/detector_replay_plane.yaml" >"$work/detector.log" 2>&1 &
detector_pid=$!

# Wait until the detector reports on PROCESS_STATUS, i.e. it is subscribed.
for _ in $(seq 50); do
  [ -s "$work/recorded.lcmlog" ] && break
  sleep 0.1
done
sleep 0.3
lcm-logplayer "$fixtures/detector_replay_input.lcmlog"
sleep 0.5
stop_process "$detector_pid" detector "$work/detector.log"
stop_logger
"$checker" "$work/recorded.lcmlog" --expected "$fixtures/detector_replay_expected.lcmlog"

#!/usr/bin/env bash
# The controller as a real process on a private LCM bus, fed the detector's recorded outputs by
# lcm-logplayer: a command per frame, a zero "stale" command once the inputs stop, STOP at SIGTERM.
set -euo pipefail
controller=$1
checker=$2
fixtures=$3
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../scripts/private_bus.sh" "$@"
source "$here/lib.sh"

start_logger "$work/recorded.lcmlog"
"$controller" >"$work/controller.log" 2>&1 &
controller_pid=$!
sleep 0.8
lcm-logplayer "$fixtures/detector_replay_expected.lcmlog" >/dev/null
sleep 0.6
stop_process "$controller_pid" controller "$work/controller.log"
stop_logger
"$checker" "$work/recorded.lcmlog"

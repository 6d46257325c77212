#!/usr/bin/env bash
# The controller as a real process on a private LCM bus, fed the detector's recorded outputs by
# poleguard_logplayer --restamp: a command per frame, a zero "stale" command once the inputs stop,
# STOP at SIGTERM. Played as recorded (frames captured long ago), the same log moves nothing.
set -euo pipefail
controller=$1
checker=$2
fixtures=$3
logplayer=$4
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../scripts/private_bus.sh" "$@"
source "$here/lib.sh"

start_logger "$work/recorded.lcmlog"
"$controller" >"$work/controller.log" 2>&1 &
controller_pid=$!
sleep 0.8
# Restamped: the controller refuses frames captured over 200 ms ago, as a log's are.
"$logplayer" -q --restamp "$fixtures/detector_replay_expected.lcmlog" >/dev/null
sleep 0.6
stop_process "$controller_pid" controller "$work/controller.log"
stop_logger
"$checker" "$work/recorded.lcmlog"

# As recorded: every frame is years old, every command a zero "stale" one.
start_logger "$work/as_recorded.lcmlog"
"$controller" >"$work/controller2.log" 2>&1 &
controller_pid=$!
sleep 0.8
lcm-logplayer "$fixtures/detector_replay_expected.lcmlog" >/dev/null
sleep 0.3
stop_process "$controller_pid" controller "$work/controller2.log"
stop_logger
"$checker" "$work/as_recorded.lcmlog" --stale-only

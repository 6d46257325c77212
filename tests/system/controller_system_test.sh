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

lcm-logger -q -f "$work/recorded.lcmlog" &
logger_pid=$!
"$controller" >"$work/controller.log" 2>&1 &
controller_pid=$!
sleep 0.8
lcm-logplayer "$fixtures/detector_replay_expected.lcmlog" >/dev/null
sleep 0.6
kill -TERM "$controller_pid"
status=0
wait "$controller_pid" || status=$?
sleep 0.3
kill -INT "$logger_pid"
wait "$logger_pid" || true
cat "$work/controller.log"
[ "$status" -eq 0 ] || fail "controller exited with $status"
"$checker" "$work/recorded.lcmlog"

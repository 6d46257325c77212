#!/usr/bin/env bash
# base_driver under a flood and after a stall, against the simulated robot behind P2OS, in real time.
# 1. 1000 signed commands a second for 3 s: it drains its queue every turn (it once took one message
#    a turn, about 200 a second, and lost the rest while saying "dropped 0"): every command is
#    received or counted lost, received + lost = sent.
# 2. 0.6 m/s commanded at 30 Hz; base_driver frozen (SIGSTOP) for 4 s while they keep coming, then
#    the commands stop and it resumes (SIGCONT): it once drove 267 ms on commands 2.7-3.0 s old.
#    Every queued command is older than 200 ms by its frame's utime: none is acted on, the robot
#    (halted by the Pioneer's watchdog meanwhile) stays at rest.
#   stalled_base_driver_test.sh BUILD_DIR
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
build=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
cat > "$work/world.yaml" <<YAML
name: empty_hall
description: nothing but floor
room: {min: [-20.0, -20.0], max: [20.0, 20.0]}
robot_start: [0.0, 0.0, 0.0]
YAML
send=$build/tools/poleguard_send_velocity
start_logger "$work/bus.lcmlog"
"$build/simulator/poleguard_simulator" --world "$work/world.yaml" --mode realtime --duration-s 0 --no-depth \
  --p2os-tcp 127.0.0.1:8116 > "$work/simulator.log" 2>&1 &
sleep 0.5
"$build/base_driver/poleguard_base_driver" --tcp 127.0.0.1:8116 > "$work/base_driver.log" 2>&1 &
base_pid=$!
for _ in $(seq 100); do grep -q "robot '" "$work/base_driver.log" && break; sleep 0.1; done
grep -q "robot '" "$work/base_driver.log" || fail "base_driver did not open the session"

flood=$("$send" --linear 0.1 --rate 1000 --duration 3 | grep -o "sent [0-9]*" | grep -o "[0-9]*")
sleep 1
"$send" --linear 0.6 --rate 30 --duration 6 > "$work/stalled_sender.log" &
sender_pid=$!
sleep 2
kill -STOP "$base_pid"
wait "$sender_pid"
stalled=$(grep -o "sent [0-9]*" "$work/stalled_sender.log" | grep -o "[0-9]*")
sleep 0.2
resumed_at=$(date +%s%6N)
kill -CONT "$base_pid"
sleep 2.5
stop_process "$base_pid" base_driver "$work/base_driver.log"
stop_logger
echo "sent: $flood in the flood, $stalled around the stall; resumed at $resumed_at"
"$build/tests/poleguard_check_status" "$work/bus.lcmlog" "base_driver.received+base_driver.lost == $((flood + stalled))" \
  "base_driver.dropped >= 30" "base_driver.rejected == 0" ||
  fail "commands were lost uncounted, or the queued ones were not dropped"
"$build/tests/poleguard_check_motion_after" "$work/bus.lcmlog" "$resumed_at" 0.005 0.01 ||
  fail "the robot moved on commands that queued while base_driver was stalled"
echo "stalled base_driver: received + lost = sent ($((flood + stalled))), queued commands dropped, the robot stayed at rest"

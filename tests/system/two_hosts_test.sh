#!/usr/bin/env bash
# Two hosts on one machine: a robot side and a desk side in two network namespaces joined only by a
# veth pair (nothing else is connected to it), LCM with ttl=1. The robot side runs the simulator (real
# time, the robot's side of P2OS), base_driver, the detector and the controller in guard mode; the
# desk side runs lcm-logger, the viewer and poleguard_teleop (keys on a pipe: forward at 0.2 m/s),
# and must receive every channel; the robot must drive as the desk asks. Needs root (ip netns).
#   two_hosts_test.sh BUILD_DIR
set -euo pipefail
build=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
robot=pg-robot-$$ desk=pg-desk-$$
work=$(mktemp -d)
url="udpm://239.255.76.67:7667?ttl=1&recv_buf_size=8388608"
cleanup() {
  for ns in "$robot" "$desk"; do
    for pid in $(ip netns pids "$ns" 2> /dev/null); do kill -TERM "$pid" 2> /dev/null || true; done
  done
  sleep 0.5
  for ns in "$robot" "$desk"; do
    for pid in $(ip netns pids "$ns" 2> /dev/null); do kill -KILL "$pid" 2> /dev/null || true; done
    ip netns del "$ns" 2> /dev/null || true
  done
  rm -rf "$work"
}
trap cleanup EXIT
"${POLEGUARD_KEYGEN:?POLEGUARD_KEYGEN names poleguard_keygen (ctest sets it)}" --output "$work/bus.key" > /dev/null
export POLEGUARD_KEY_FILE=$work/bus.key  # both hosts hold the bus key (here: the one file)
fail() {
  echo "FAILED: $*"
  exit 1
}

ip netns add "$robot"
ip netns add "$desk"
ip link add "pgr$$" type veth peer name "pgd$$"
ip link set "pgr$$" netns "$robot"
ip link set "pgd$$" netns "$desk"
setup() {  # NAMESPACE DEVICE ADDRESS
  ip -n "$1" link set lo up
  ip -n "$1" addr add "$3/24" dev "$2"
  ip -n "$1" link set "$2" up
  ip -n "$1" link set "$2" multicast on
  ip -n "$1" route add 224.0.0.0/4 dev "$2"
}
setup "$robot" "pgr$$" 10.77.0.1
setup "$desk" "pgd$$" 10.77.0.2
on() { local ns=$1; shift; ip netns exec "$ns" env LCM_DEFAULT_URL="$url" "$@"; }

world=$root/worlds/bridges.yaml
on "$robot" "$build/simulator/poleguard_simulator" --world "$world" --write-calibration "$work/plane.yaml" > /dev/null
on "$robot" "$build/simulator/poleguard_simulator" --world "$world" --mode realtime --duration-s 0 \
  --p2os-tcp 127.0.0.1:8104 > "$work/simulator.log" 2>&1 &
sleep 0.5
on "$robot" "$build/base_driver/poleguard_base_driver" --tcp 127.0.0.1:8104 > "$work/base_driver.log" 2>&1 &
on "$robot" "$build/detector/poleguard_detector" --plane "$work/plane.yaml" > "$work/detector.log" 2>&1 &
on "$robot" "$build/controller/poleguard_controller" --mode guard > "$work/controller.log" 2>&1 &
on "$robot" "$build/logplayer/poleguard_logplayer" -q --loop 0 --channels GROUND_PLANE \
  "$root/tests/fixtures/detector_replay_input.lcmlog" > /dev/null 2>&1 &
# The desk listens once the robot's side is up (base_driver has the Pioneer's session: a loaded
# machine, or a sanitized build, takes longer than a fixed pause).
for _ in $(seq 100); do grep -q "robot '" "$work/base_driver.log" 2>/dev/null && break; sleep 0.1; done
grep -q "robot '" "$work/base_driver.log" || { cat "$work/base_driver.log"; fail "base_driver did not open the session in 10 s"; }
on "$desk" lcm-logger -q -f "$work/desk.lcmlog" &
on "$desk" "$build/viewer/poleguard_viewer" --headless --plane "$work/plane.yaml" --snapshot-dir "$work/viewer" \
  --every-s 1 --duration-s 6 > "$work/viewer.log" 2>&1 &
viewer_pid=$!
# Teleop on the desk: the robot follows it through its controller's guard.
mkfifo "$work/keys"
on "$desk" "$build/teleop/poleguard_teleop" < "$work/keys" > "$work/teleop.log" 2>&1 &
exec 3> "$work/keys"
sleep 1
printf 'wwww' >&3
wait "$viewer_pid" || { cat "$work/viewer.log"; fail "the desk's viewer failed"; }
cat "$work/viewer.log"
for pid in $(ip netns pids "$desk"); do kill -INT "$pid" 2> /dev/null || true; done
sleep 0.5
exec 3>&-
tail -n 3 "$work/teleop.log"
grep -q "command +0.20 m/s +0.00 rad/s | as requested: request of teleop" "$work/teleop.log" ||
  fail "the robot's controller did not follow the desk's teleop to the 0.2 m/s asked"
for channel in DEPTH GROUND_PLANE OBSTACLE_GRID DEPTH_VALIDITY VELOCITY_COMMAND VELOCITY_REQUEST BASE_STATE SIM_TRUTH PROCESS_STATUS; do
  n=$("$build/tests/poleguard_check_replay_timing" "$work/desk.lcmlog" "$work/desk.lcmlog" "$channel" "$channel" 0 any |
      grep -o '^[0-9]*' || true)
  [ "${n:-0}" -gt 0 ] || fail "the desk received no $channel"
  echo "desk: $n $channel"
done
frames=$("$build/tests/poleguard_check_replay_timing" "$work/desk.lcmlog" "$work/desk.lcmlog" DEPTH DEPTH 0 any | grep -o '^[0-9]*')
[ "$frames" -gt 90 ] || fail "the desk got only $frames DEPTH frames in about 6 s at 30 Hz"
snapshots=("$work"/viewer/viewer_*.png)
[ "${#snapshots[@]}" -ge 3 ] || fail "the desk's viewer wrote ${#snapshots[@]} snapshots"
echo "two hosts: the desk received every channel ($frames DEPTH frames), its viewer ${#snapshots[@]} snapshots; the robot followed the desk's teleop"

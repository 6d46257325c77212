#!/usr/bin/env bash
# base_driver against the emulated Pioneer over TCP and over a pseudo-terminal, on a private LCM bus:
# the handshake; 0.2 m/s for 2 s gives odometry within 2 cm of what the robot integrated; killing
# the command source (SIGKILL) stops the robot; over TCP, a robot that goes away and comes back is
# reconnected to; SIGTERM stops it, disables the motors and closes. Odometry is compared with the
# pose of the robot the driver was last connected to.
set -euo pipefail
base_driver=$1
emulator=$2
send_velocity=$3
checker=$4
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../scripts/private_bus.sh" "$@"
source "$here/lib.sh"

wait_for() {  # wait_for FILE PATTERN SECONDS
  for _ in $(seq $((${3} * 20))); do
    grep -q "$2" "$1" && return 0
    sleep 0.05
  done
  fail "no '$2' in $1 within $3 s: $(cat "$1")"
}
seconds_of() { grep -m1 "$2" "$1" | awk '{print $3}'; }

run_case() {  # run_case NAME (tcp|pty)
  local name=$1 mode=$2 dir="$work/$1"
  mkdir -p "$dir"
  echo "--- $name"
  if [ "$mode" = tcp ]; then
    "$emulator" --tcp 127.0.0.1:8101 >"$dir/robot.log" 2>&1 &
    local robot_pid=$!
    wait_for "$dir/robot.log" "listening on" 5
    local link_args=(--tcp 127.0.0.1:8101)
  else
    "$emulator" --pty >"$dir/robot.log" 2>&1 &
    local robot_pid=$!
    wait_for "$dir/robot.log" "^pty " 5
    local link_args=(--serial "$(awk '/^pty /{print $2}' "$dir/robot.log")" --baud 115200)
  fi
  start_logger "$dir/recorded.lcmlog"
  "$base_driver" "${link_args[@]}" >"$dir/base.log" 2>&1 &
  local base_pid=$!
  wait_for "$dir/robot.log" "motors enabled" 5

  # 0.2 m/s for 2 s, then nothing: the driver stops the robot within 200 ms, which brakes to rest.
  "$send_velocity" --linear 0.2 --duration 2 --rate 20
  sleep 1.2
  grep -q "^stopped" "$dir/robot.log" || fail "$name: the robot did not come to rest"

  # A command source killed mid-stream: the robot stops.
  "$send_velocity" --linear 0.2 --duration 30 --rate 20 &
  local source_pid=$!
  sleep 1.5
  [ "$(grep -c "^moving" "$dir/robot.log")" -eq 2 ] || fail "$name: the robot did not move again (exactly once more)"
  kill -KILL "$source_pid"
  wait "$source_pid" 2>/dev/null || true
  sleep 1.0
  [ "$(grep -c '^stopped' "$dir/robot.log")" -ge 2 ] || fail "$name: the robot kept moving after the source died"

  if [ "$mode" = tcp ]; then
    # The robot goes away and comes back: the driver reconnects, stops it first and drives on.
    kill -TERM "$robot_pid"
    wait "$robot_pid" || true
    cp "$dir/robot.log" "$dir/robot-first.log"
    "$emulator" --tcp 127.0.0.1:8101 >"$dir/robot.log" 2>&1 &
    robot_pid=$!
    wait_for "$dir/robot.log" "motors enabled" 10
    wait_for "$dir/base.log" "link to 127.0.0.1:8101 lost" 1
    "$send_velocity" --linear 0.1 --duration 1 --rate 20
    sleep 1.0
    grep -q "^moving" "$dir/robot.log" || fail "$name: no motion after reconnecting"
    echo "reconnected: $(grep -c 'connected to' "$dir/base.log") connections"
  fi

  # SIGPIPE (a TCP peer that vanished mid-write) does not kill it.
  kill -PIPE "$base_pid"
  sleep 0.2
  kill -0 "$base_pid" 2>/dev/null || fail "$name: SIGPIPE killed base_driver"

  # SIGTERM: stop, motors off, CLOSE.
  stop_process "$base_pid" "$name: base_driver" "$dir/base.log"
  wait_for "$dir/robot.log" "session closed" 3
  grep -q "motors disabled" "$dir/robot.log" || fail "$name: motors not disabled"
  stop_logger
  kill -TERM "$robot_pid"
  wait "$robot_pid" || true
  cat "$dir/robot.log"
  local x y
  x=$(awk '/^final/{print $3}' "$dir/robot.log")
  y=$(awk '/^final/{print $5}' "$dir/robot.log")
  # Every VEL and RVEL came while the motors were on: the protective stop follows ENABLE.
  grep -q "motion_dropped 0$" "$dir/robot.log" || fail "$name: the robot dropped motion commands sent while its motors were off"
  local down_flag=()
  [ "$mode" = tcp ] && down_flag=(--link-went-down)
  "$checker" "$dir/recorded.lcmlog" "$x" "$y" "${down_flag[@]}"
}

run_case tcp tcp
run_case pty pty
echo "base_driver system test: 2 passed, 0 failed"

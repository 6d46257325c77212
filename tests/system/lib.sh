# Sourced by the system tests after private_bus.sh: a scratch folder that goes away with every
# process the test started, a fresh bus key in it (POLEGUARD_KEY_FILE; ctest gives POLEGUARD_KEYGEN),
# and fail().
work=$(mktemp -d)
new_bus_key "${POLEGUARD_KEYGEN:?POLEGUARD_KEYGEN names poleguard_keygen (ctest sets it)}" "$work"
cleanup() {
  kill $(jobs -p) 2>/dev/null || true
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAILED: $*"
  exit 1
}
# start_logger FILE [CHANNELS]: records the bus (or the channels matching CHANNELS) into FILE;
# stop_logger ends it.
start_logger() {
  lcm-logger -q -c "${2:-.*}" -f "$1" &
  logger_pid=$!
  # lcm-logger says nothing once it listens: give it that long (on a loaded machine, a process
  # started at once had its first message go by unrecorded).
  sleep 0.5
}
stop_logger() {
  sleep 0.3
  kill -INT "$logger_pid"
  wait "$logger_pid" || true
}
# stop_process PID NAME [LOG]: SIGTERM, print its LOG, and fail unless it exits 0.
stop_process() {
  kill -TERM "$1"
  local status=0
  wait "$1" || status=$?
  [ -z "${3:-}" ] || cat "$3"
  [ "$status" -eq 0 ] || fail "$2 exited with $status"
}
# write_stack_launch BUILD WORLD PORT RESTART_DELAY_S CHANNELS [SIMULATOR_FLAG...]: $work/launch.yaml
# for poleguard_launch with the stack as on the robot: calibration, the simulator in real time behind
# P2OS on 127.0.0.1:PORT, base_driver, detector, controller; lcm-logger records CHANNELS into
# $work/bus.lcmlog. Append more processes with `cat >> "$work/launch.yaml"`.
write_stack_launch() {
  local build=$1 world=$2 port=$3 delay=$4 channels=$5
  shift 5
  local extra=""
  for flag in "$@"; do extra+="$flag, "; done
  cat > "$work/launch.yaml" <<YAML
log_dir: $work/logs
record: {enabled: true, file: $work/bus.lcmlog, channels: "$channels"}
restart_delay_s: $delay
processes:
  - {name: calibration, once: true, command: [$build/simulator/poleguard_simulator, --world, $world, --write-calibration, $work/plane.yaml]}
  - {name: simulator, command: [$build/simulator/poleguard_simulator, --world, $world, --mode, realtime, --duration-s, "0",
     $extra--p2os-tcp, "127.0.0.1:$port"]}
  - {name: base_driver, command: [$build/base_driver/poleguard_base_driver, --tcp, "127.0.0.1:$port"]}
  - {name: detector, command: [$build/detector/poleguard_detector, --plane, $work/plane.yaml]}
  - {name: controller, command: [$build/controller/poleguard_controller]}
YAML
}
# launch_controller_in_mode MODE: the controller of $work/launch.yaml (write_stack_launch's) in MODE
# (guard, goal); then poleguard_launch started on it, in the background ($launch_pid), and waited for
# until the controller has started.
launch_controller_in_mode() {
  sed -i "s|poleguard_controller\]|poleguard_controller, --mode, $1]|" "$work/launch.yaml"
  grep -q -- "--mode, $1" "$work/launch.yaml" || fail "could not put the controller in $1 mode"
  "$build/launch/poleguard_launch" "$work/launch.yaml" > "$work/launch.log" 2>&1 &
  launch_pid=$!
  wait_for_launch_line "controller started" || fail "the controller did not start"
}
# pid_of NAME: the pid poleguard_launch last reported for NAME in $work/launch.log.
pid_of() { grep -o "$1 started (pid [0-9]*" "$work/launch.log" | tail -n 1 | grep -o '[0-9]*$'; }
# Waits (up to 60 s) until poleguard_launch's log holds a line matching the pattern; false if never.
wait_for_launch_line() {
  for _ in $(seq 600); do
    grep -q "$1" "$work/launch.log" 2> /dev/null && return 0
    sleep 0.1
  done
  return 1
}
# stop_launch_unrestarted PID: SIGINT to poleguard_launch, its log printed; fails if it exited with an
# error or restarted any process meanwhile.
stop_launch_unrestarted() {
  kill -INT "$1"
  wait "$1" || { cat "$work/launch.log"; fail "poleguard_launch exited with an error"; }
  cat "$work/launch.log"
  if grep -q "again" "$work/launch.log"; then fail "a process was restarted"; fi
}

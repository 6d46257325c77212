# Sourced by the system tests after private_bus.sh: a scratch folder that goes away with every
# process the test started, and fail().
work=$(mktemp -d)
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
# start_logger FILE: records the bus into FILE; stop_logger ends it.
start_logger() {
  lcm-logger -q -f "$1" &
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

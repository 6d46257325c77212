#!/usr/bin/env bash
# Every program's command line: --help prints the usage with the options' defaults (exit 0),
# --version the project's version (exit 0); base_driver's flags that do not mix are refused,
# naming why (exit 2). Nothing here talks on a bus.
#   flags_test.sh BUILD_DIR
set -euo pipefail
build=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
fail() {
  echo "FAILED: $*"
  exit 1
}
version=$(awk -F'[()]' '/^project\(poleguard VERSION/ { split($2, a, " "); print a[3] }' "$root/CMakeLists.txt")
[ -n "$version" ] || fail "no version in CMakeLists.txt"
programs=$(find "$build" -path "$build/tests" -prune -o -path "$build/bench" -prune -o -path "$build/fuzz-clang" -prune -o \
  -maxdepth 2 -type f -executable -name 'poleguard_*' -print | sort)
count=0
for program in $programs; do
  name=$(basename "$program")
  out=$("$program" --help 2>&1) || fail "$name --help exited $?"
  grep -q "^Usage: " <<< "$out" || fail "$name --help printed no usage"
  grep -q -- "--version" <<< "$out" || fail "$name --help names no --version"
  out=$("$program" --version 2>&1) || fail "$name --version exited $?"
  grep -q "^poleguard $version (" <<< "$out" || fail "$name --version said '$out'"
  count=$((count + 1))
done
[ "$count" -ge 25 ] || fail "only $count programs found in $build"
# Defaults in the help: the log player's speed, the launcher's table.
"$build/logplayer/poleguard_logplayer" --help | grep -q -- "-s,--speed FLOAT=1 " || fail "the log player's help has no default speed"
"$build/launch/poleguard_launch" --help | grep -q -- "--table TEXT:{auto,on,off}=auto" || fail "the launcher's help has no default table"
for script in run_scenario.sh plot_timeline.sh; do
  "$root/scripts/$script" --help > /dev/null || fail "scripts/$script --help exited $?"
done
refused() {  # PATTERN ARGS...: base_driver refuses ARGS with exit 2, saying PATTERN
  local pattern=$1 status=0
  shift
  out=$("$build/base_driver/poleguard_base_driver" "$@" 2>&1) || status=$?
  [ "$status" -eq 2 ] && grep -q -- "$pattern" <<< "$out" || fail "base_driver $*: exit $status, '$out'"
}
refused "--baud 9600 is a serial port's speed, but the base is reached over TCP" --baud 9600
refused "--baud 9600 is a serial port's speed" --tcp 127.0.0.1:8101 --baud 9600
refused "--baud must be 9600, 19200, 38400, 57600 or 115200, got 1234" --serial /dev/ttyUSB0 --baud 1234
refused "give --serial or --tcp, not both" --serial /dev/ttyUSB0 --tcp 127.0.0.1:8101
refused "--tcp wants host:port (a port 1 to 65535)" --tcp 127.0.0.1:99999
echo "flags: $count programs answer --help and --version ($version); base_driver refuses 5 bad mixes"

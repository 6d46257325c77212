#!/usr/bin/env bash
# The real sensor_driver binary under fakenect (Debian's freenect package) on a private LCM bus: a
# dump of 10 copies of the real NYU raw frame arrives whole, as raw and as millimetres; a dump made by
# poleguard_fakenect_dump from the simulated replay fixture arrives frame for frame; the end of a
# dump does not hang the driver; with no device it says so and retries.
set -euo pipefail
driver=$1
checker=$2
frame=$3
dump_tool=$4
fixture=$5
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../scripts/private_bus.sh" "$@"
source "$here/lib.sh"

# fakenect's wrapper script does not exec the program, so a signal would reach the script, not the
# driver: set its environment here instead (shared/KINECT.md).
fakenect_lib=$(dirname "$(ls /usr/lib/*/fakenect/libfreenect.so | head -1)")
dump="$work/dump"
mkdir -p "$dump"
for i in $(seq 0 9); do
  name=$(awk -v i="$i" 'BEGIN { printf "d-%.6f-%d.pgm", 1700000000 + i / 30.0, 1000000 + i * 1000 }')
  cp "$frame" "$dump/$name"
  echo "$name" >>"$dump/INDEX.txt"
done

run_format() {  # run_format raw_11bit|millimetres
  # retry_s 10: the dump plays once within the test (a retry would replay it).
  printf 'format: %s\nretry_s: 10\n' "$1" >"$work/$1.yaml"
  start_logger "$work/$1.lcmlog"
  FAKENECT_PATH="$dump" LD_LIBRARY_PATH="$fakenect_lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
    "$driver" -c "$work/$1.yaml" >"$work/$1.log" 2>&1 &
  local pid=$!
  sleep 1.5  # the dump plays in 0.3 s
  stop_process "$pid" "sensor_driver ($1)" "$work/$1.log"
  stop_logger
  grep -q "stream ended" "$work/$1.log" || fail "the end of the dump went unnoticed"
  "$checker" "$work/$1.lcmlog" "$frame" "$1" 10
}

echo "--- raw 11-bit"
run_format raw_11bit
echo "--- millimetres"
run_format millimetres

echo "--- simulated frames: the replay fixture's log turned into a dump"
"$dump_tool" to-dump "$fixture" "$work/sim"
printf 'format: raw_11bit\nretry_s: 10\n' >"$work/sim.yaml"
start_logger "$work/sim.lcmlog"
FAKENECT_PATH="$work/sim" LD_LIBRARY_PATH="$fakenect_lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
  "$driver" -c "$work/sim.yaml" >"$work/sim.log" 2>&1 &
pid=$!
sleep 2.0  # 24 frames at 30 Hz
stop_process "$pid" "sensor_driver (simulated)" "$work/sim.log"
stop_logger
"$checker" "$work/sim.lcmlog" "$fixture" raw_11bit 24
# And back: the dump to a log again, frame for frame.
"$dump_tool" to-log "$work/sim" "$work/back.lcmlog"
"$checker" "$work/back.lcmlog" "$fixture" raw_11bit 24 --no-status

echo "--- no device"
printf 'retry_s: 0.2\n' >"$work/none.yaml"
"$driver" -c "$work/none.yaml" >"$work/none.log" 2>&1 &
pid=$!
sleep 1.0
stop_process "$pid" "sensor_driver (no device)" "$work/none.log"
grep -q "no Kinect at index 0; retrying every 0.2 s" "$work/none.log" || fail "no clear message without a device"
echo "sensor_driver system test: 4 passed, 0 failed"

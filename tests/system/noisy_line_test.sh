#!/usr/bin/env bash
# base_driver and the emulated Pioneer over a noisy line (poleguard_noisy_line between them: bits
# flipped, bytes lost and sent twice, 0.3 % each, for the first 4 s), 0.2 m/s commanded for 7 s:
# no corrupted command is acted on (the robot never goes faster than commanded), the noise is seen
# and dropped by the robot's parser, and the link recovers (the robot drives, and stops when the
# commands stop).
#   noisy_line_test.sh BASE_DRIVER EMULATOR SEND_VELOCITY NOISY_LINE
set -euo pipefail
base_driver=$1 emulator=$2 send_velocity=$3 noisy_line=$4
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
"$emulator" --tcp 127.0.0.1:8111 > "$work/robot.log" 2>&1 &
robot=$!
"$noisy_line" --listen 127.0.0.1:8110 --to 127.0.0.1:8111 --flip 0.003 --drop 0.003 --duplicate 0.003 --noise-s 4 \
  > "$work/line.log" 2>&1 &
line=$!
sleep 0.3
"$base_driver" --tcp 127.0.0.1:8110 > "$work/base_driver.log" 2>&1 &
base=$!
sleep 1.5
"$send_velocity" --linear 0.2 --duration 7 --rate 20
sleep 1.5  # base_driver's stale stop, then braking
stop_process "$base" base_driver
kill -TERM "$robot" "$line"
wait "$robot" "$line" || true
cat "$work/line.log"
final=$(grep '^final' "$work/robot.log")
echo "$final"
value() { echo "$final" | awk -v k="$1" '{ for (i = 1; i < NF; ++i) if ($i == k) print $(i + 1) }'; }
noise=$(( $(value bad_checksums) + $(value bad_lengths) + $(value skipped_bytes) ))
[ "$noise" -gt 0 ] || fail "the robot's parser saw no noise: the test did not test anything"
awk -v v="$(value max_linear_mps)" 'BEGIN { exit !(v <= 0.2 + 1e-6) }' || fail "the robot went faster than commanded"
awk -v v="$(value linear_mps)" 'BEGIN { exit !(v == 0) }' || fail "the robot still moves after the commands stopped"
awk -v x="$(value x_m)" 'BEGIN { exit !(x > 0.5) }' || fail "the robot hardly moved: the link did not carry commands"
echo "noisy line: $noise bad bytes or packets dropped by the robot, never faster than commanded, at rest at the end"

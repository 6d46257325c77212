#!/usr/bin/env bash
# Calibration end to end on a private LCM bus: poleguard_calibrate captures live DEPTH frames (the
# replay fixture played by lcm-logplayer), fits and writes the plane file; poleguard_detector loads
# it and processes every frame. Then the refusals: an implausible fit and no sensor at all.
set -euo pipefail
calibrate=$1
detector=$2
checker=$3
fixtures=$4
real_data=$5
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../scripts/private_bus.sh" "$@"
source "$here/lib.sh"

echo "--- live capture"
"$calibrate" -o "$work/plane.yaml" --frames 10 >"$work/calibrate.log" 2>&1 &
calibrate_pid=$!
sleep 0.5
lcm-logplayer "$fixtures/detector_replay_input.lcmlog" >/dev/null
status=0
wait "$calibrate_pid" || status=$?
cat "$work/calibrate.log"
[ "$status" -eq 0 ] || fail "calibration exited with $status"
[ -f "$work/plane_mask.png" ] || fail "no mask beside the plane file"
# The fixture's camera is 0.55 m up, pitched 12 degrees down.
height=$(awk '/^camera_height_m:/ {print $2}' "$work/plane.yaml")
pitch=$(awk '/^pitch_deg:/ {print $2}' "$work/plane.yaml")
awk -v h="$height" -v p="$pitch" 'BEGIN { exit !((h - 0.55)^2 < 0.005^2 && (p - 12)^2 < 0.3^2) }' ||
  fail "plane file says height $height m, pitch $pitch deg; expected 0.55 m, 12 deg"
echo "plane file: height $height m, pitch $pitch deg"

echo "--- the detector loads it"
start_logger "$work/recorded.lcmlog"
"$detector" --plane "$work/plane.yaml" >"$work/detector.log" 2>&1 &
detector_pid=$!
sleep 0.8
lcm-logplayer "$fixtures/detector_replay_input.lcmlog" >/dev/null
sleep 0.5
stop_process "$detector_pid" detector "$work/detector.log"
stop_logger
grep -q "plane $work/plane.yaml: camera height 0.55" "$work/detector.log" || fail "detector did not load the plane"
"$checker" "$work/recorded.lcmlog" --frames 24

echo "--- an implausible fit is refused"
printf 'fit:\n  max_camera_height_m: 1.0\n' >"$work/strict.yaml"
status=0
"$calibrate" -o "$work/refused.yaml" -c "$work/strict.yaml" --from-file "$real_data/cape_tunnel/Data/seq_example/depth_0.png" \
  --file-format mm --intrinsics 575.93 576.41 315.15 230.59 >"$work/refused.log" 2>&1 || status=$?
cat "$work/refused.log"
[ "$status" -eq 3 ] || fail "expected exit 3, got $status"
grep -q "refused: camera height 1.3" "$work/refused.log" || fail "no reason given"
[ ! -e "$work/refused.yaml" ] || fail "a refused fit wrote a plane file"

echo "--- no sensor"
printf 'timeout_s: 0.5\n' >"$work/quick.yaml"
status=0
"$calibrate" -o "$work/none.yaml" -c "$work/quick.yaml" >"$work/none.log" 2>&1 || status=$?
cat "$work/none.log"
[ "$status" -eq 3 ] || fail "expected exit 3, got $status"
grep -q "no usable DEPTH frame" "$work/none.log" || fail "no clear message"
echo "--- files: nothing guessed"
cape=$real_data/cape_tunnel/Data/seq_example/depth_0.png
# A frame of shared/data/real is read as its table says: the CAPE floor at 1.360 m (default Kinect
# intrinsics gave 1.321 m).
"$calibrate" -o "$work/cape.yaml" --from-file "$cape" > "$work/cape.log" 2>&1 || { cat "$work/cape.log"; fail "the CAPE frame was refused"; }
grep -q "the real frame cape_tunnel (shared/data/real): its format and intrinsics 575.93 576.41 315.15 230.59" "$work/cape.log" ||
  { cat "$work/cape.log"; fail "the frame table's intrinsics were not said"; }
height=$(awk '/^camera_height_m:/ {print $2}' "$work/cape.yaml")
awk -v h="$height" 'BEGIN { exit !((h - 1.360)^2 < 0.002^2) }' || fail "the CAPE floor at $height m, not 1.360 m"
# Any other file needs its intrinsics; units need their scale; a colour image is said to be one.
cp "$cape" "$work/mine.png"
expect_refusal() {  # WHAT PATTERN ARGS...: exit 2 and PATTERN in the output
  local what=$1 pattern=$2 status=0
  shift 2
  "$calibrate" -o "$work/x.yaml" "$@" > "$work/x.log" 2>&1 || status=$?
  [ "$status" -eq 2 ] && grep -q -- "$pattern" "$work/x.log" || { cat "$work/x.log"; fail "$what: exit $status"; }
  [ ! -e "$work/x.yaml" ] || fail "$what: a plane file was written"
}
expect_refusal "no intrinsics" "give the camera's --intrinsics fx fy cx cy" --from-file "$work/mine.png"
expect_refusal "units without a scale" "--file-format units needs --units-per-metre" --from-file "$work/mine.png" \
  --file-format units --intrinsics 575.93 576.41 315.15 230.59
expect_refusal "a colour image" "rgb_0.png: a colour image (3 channels) of 8-bit samples, not a depth image" \
  --from-file "$real_data/cape_tunnel/Data/seq_example/rgb_0.png" --intrinsics 575.93 576.41 315.15 230.59
# The TUM desk frame (the table: no floor below): its fit is the desk top, refused.
status=0
"$calibrate" -o "$work/desk.yaml" --from-file "$real_data/slambook2_nyu_tum/ch7/1_depth.png" > "$work/desk.log" 2>&1 || status=$?
[ "$status" -eq 3 ] && grep -q "refused: .* below this plane .*it is not the floor (a table or desk top?)" "$work/desk.log" ||
  { cat "$work/desk.log"; fail "the TUM desk top was taken as the floor (exit $status)"; }
echo "calibrate system test: 9 passed, 0 failed"

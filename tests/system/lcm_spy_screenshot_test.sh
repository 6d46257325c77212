#!/usr/bin/env bash
# lcm-spy, with poleguard's types, under Xvfb, and the viewer (headless, PNG snapshots) watching a live run: the simulator (real time, the
# robot's side of P2OS), base_driver, the detector, the controller, poleguard_teleop (its keys on a
# pipe: requests at rest) and GROUND_PLANE from a log, on a private bus. Writes the screenshot to
# OUT_PNG and checks that lcm-spy found all 14 types (GOAL and GOAL_STATUS are not live: no
# controller in goal mode), that all 10 channels were live while it
# watched, and that the picture is a window, not a blank screen.
#   lcm_spy_screenshot_test.sh BUILD_DIR FIXTURES OUT_PNG
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
build=$1 fixtures=$2 out_png=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
world=$root/worlds/open_room.yaml

Xvfb :87 -screen 0 1280x900x24 -nolisten tcp > "$work/xvfb.log" 2>&1 &
Xvfb :88 -screen 0 1280x900x24 -nolisten tcp > "$work/xvfb2.log" 2>&1 &
sleep 1
"$build/simulator/poleguard_simulator" --world "$world" --write-calibration "$work/plane.yaml" > /dev/null
"$build/simulator/poleguard_simulator" --world "$world" --mode realtime --duration-s 0 --p2os-tcp 127.0.0.1:8103 \
  > "$work/simulator.log" 2>&1 &
sleep 0.5
"$build/base_driver/poleguard_base_driver" --tcp 127.0.0.1:8103 > "$work/base_driver.log" 2>&1 &
"$build/detector/poleguard_detector" --plane "$work/plane.yaml" > "$work/detector.log" 2>&1 &
printf 'local_map: {enabled: true}\n' > "$work/controller.yaml"  # so that LOCAL_MAP is live too
"$build/controller/poleguard_controller" --config "$work/controller.yaml" > "$work/controller.log" 2>&1 &
mkfifo "$work/keys"
"$build/teleop/poleguard_teleop" < "$work/keys" > "$work/teleop.log" 2>&1 &
exec 3> "$work/keys"
# The log's lone GROUND_PLANE, once each time round (every 0.8 s).
"$build/logplayer/poleguard_logplayer" -q --loop 0 --channels GROUND_PLANE "$fixtures/detector_replay_input.lcmlog" \
  > "$work/logplayer.log" 2>&1 &
DISPLAY=:87 POLEGUARD_BUILD_DIR=$build "$root/scripts/run_lcm_spy.sh" > "$work/spy.log" 2>&1 &
spy_pid=$!
"$build/viewer/poleguard_viewer" --headless --plane "$work/plane.yaml" --snapshot-dir "$work/viewer" --every-s 1 \
  --duration-s 7 > "$work/viewer.log" 2>&1 &
viewer_pid=$!
# The viewer with a window, on a display of its own.
DISPLAY=:88 "$build/viewer/poleguard_viewer" --plane "$work/plane.yaml" --duration-s 30 > "$work/viewer_window.log" 2>&1 &
window_pid=$!
# DISPLAY set, but no X server there (a dropped ssh -X): no abort, snapshots instead.
DISPLAY=:86 "$build/viewer/poleguard_viewer" --plane "$work/plane.yaml" --snapshot-dir "$work/no_x" --every-s 1 \
  --duration-s 5 > "$work/viewer_no_x.log" 2>&1 &
no_x_pid=$!
sleep 4
start_logger "$work/live.lcmlog"
sleep 4
stop_logger
mkdir -p "$(dirname "$out_png")"
xwd -root -display :87 -silent | xwdtopnm 2> /dev/null | pnmtopng > "$out_png"
kill "$spy_pid" 2> /dev/null || true
xwd -root -display :88 -silent | xwdtopnm 2> /dev/null | pnmtopng > "$(dirname "$out_png")/viewer_window.png"
kill -TERM "$window_pid"
wait "$viewer_pid" || { cat "$work/viewer.log"; fail "the viewer failed"; }
wait "$window_pid" || { cat "$work/viewer_window.log"; fail "the viewer with a window failed"; }
grep -q "viewer: a window" "$work/viewer_window.log" || fail "the viewer did not open a window on :88"
wait "$no_x_pid" || { cat "$work/viewer_no_x.log"; fail "the viewer with no X server at its DISPLAY failed"; }
grep -q "DISPLAY is :86, but no X server answers there" "$work/viewer_no_x.log" || fail "the missing X server was not said"
no_x=("$work"/no_x/viewer_*.png)
[ "${#no_x[@]}" -ge 2 ] || fail "with no X server the viewer wrote ${#no_x[@]} snapshots"
window_colours=$(pngtopnm "$(dirname "$out_png")/viewer_window.png" | ppmhist -noheader | wc -l)
[ "$window_colours" -gt 20 ] || fail "the viewer's window shows $window_colours colours: nothing drawn"
cat "$work/spy.log" "$work/viewer.log"
grep -q "Found 14 LCM types" "$work/spy.log" || fail "lcm-spy did not find poleguard's 14 types (12 channels', auth_tag_t and sonar_reading_t)"
# Every message on the bus while lcm-spy watched, decoded by lcm-spy's own type lookup and our jar:
# every channel live, none with an undecodable message.
javac -d "$work/java" -cp /usr/share/java/lcm.jar "$root/tests/SpyDecodes.java"
java -cp "/usr/share/java/lcm.jar:$build/lcmtypes/poleguard_lcmtypes_java.jar:$work/java" SpyDecodes "$work/live.lcmlog" \
  DEPTH GROUND_PLANE OBSTACLE_GRID DEPTH_VALIDITY VELOCITY_COMMAND VELOCITY_REQUEST BASE_STATE SIM_TRUTH PROCESS_STATUS \
  LOCAL_MAP ||
  fail "a channel was not live, or lcm-spy could not decode all of it"
colours=$(pngtopnm "$out_png" | ppmhist -noheader | wc -l)
[ "$colours" -gt 20 ] || fail "the screenshot has $colours colours: no window"
# The viewer's snapshots: depth, the grid and the local map side by side over the legend and a text
# line, 1616 x 534.
snapshots=("$work"/viewer/viewer_*.png)
[ "${#snapshots[@]}" -ge 4 ] || fail "the viewer wrote ${#snapshots[@]} snapshots in 7 s"
pngtopnm "${snapshots[-1]}" > "$work/snapshot.pnm"
size=$(pnmfile "$work/snapshot.pnm" | grep -o '[0-9]* by [0-9]*')
[ "$size" = "1616 by 534" ] || fail "a viewer snapshot is $size, not 1616 by 534 (depth 640, grid 480, LOCAL_MAP 480)"
# The map's panel (from x 1136) has the robot, white, at its centre.
centre=$(pamcut -left 1376 -top 240 -width 1 -height 1 "$work/snapshot.pnm" | pnmtoplainpnm | tail -n 1 | xargs)
[ "$centre" = "255 255 255" ] || fail "the map panel's centre is '$centre', not the robot (white)"
# The floor ahead (depth panel, bottom middle) is classified floor, green, with the plane file: the
# log's GROUND_PLANE, another robot's, does not replace it.
read -r red green blue < <(pamcut -left 320 -top 400 -width 1 -height 1 "$work/snapshot.pnm" | pnmtoplainpnm | tail -n 1)
[ "$green" -gt $((red + 40)) ] || fail "the floor ahead is ($red $green $blue) in the depth panel, not floor green"
cp "${snapshots[-1]}" "$(dirname "$out_png")/viewer.png"
echo "lcm-spy screenshot: $out_png ($colours colours), 14 types, 10 live channels; viewer: ${#snapshots[@]} snapshots"

#!/usr/bin/env bash
# The sensor source killed: the real sensor_driver under fakenect is the Kinect, the simulator only the
# robot (--no-depth, its P2OS side for base_driver), all under poleguard_launch in real time on a
# private bus. The dump is the clear floor ahead, rendered by the simulator, as 40 s of frames (the
# few frames rendered, linked in turn under each frame's name: a frame repeating the one before is
# a stuck camera, which the detector refuses), so the robot cruises. sensor_driver is killed with
# SIGKILL while it drives: no DEPTH, no grid, the controller's stale check sends a zero command and
# the robot brakes within 300 ms; restarted 3 s later (the dump plays from its start), it drives on.
#   kill_sensor_test.sh BUILD_DIR
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
build=$1
cat > "$work/world.yaml" <<YAML
name: empty_hall
description: nothing but floor, 40 m each way
room: {min: [-20.0, -20.0], max: [20.0, 20.0]}
robot_start: [0.0, 0.0, 0.0]
YAML

# Frames of the clear floor, from the simulator as the Kinect would see it (each its own noise), to a fakenect dump.
start_logger "$work/frame.lcmlog"
"$build/simulator/poleguard_simulator" --world "$work/world.yaml" --mode realtime --duration-s 0.2 >"$work/frame.log" 2>&1 ||
  { cat "$work/frame.log"; fail "the simulator did not render the frame"; }
stop_logger
"$build/tools/poleguard_fakenect_dump" to-dump "$work/frame.lcmlog" "$work/one"
mapfile -t frames < <(ls "$work"/one/d-*.pgm)
[ "${#frames[@]}" -ge 2 ] || fail "fewer than 2 frames in the dump"
mkdir "$work/dump"
for i in $(seq 0 1199); do
  name=$(awk -v i="$i" 'BEGIN { printf "d-%.6f-%d.pgm", 1700000000 + i / 30.0, 1000000 + i * 1000 }')
  ln -s "${frames[$((i % ${#frames[@]}))]}" "$work/dump/$name"
  echo "$name" >>"$work/dump/INDEX.txt"
done

fakenect_lib=$(dirname "$(ls /usr/lib/*/fakenect/libfreenect.so | head -1)")
printf 'retry_s: 0.5\n' >"$work/sensor_driver.yaml"
write_stack_launch "$build" "$work/world.yaml" 8109 3.0 "SIM_TRUTH|VELOCITY_COMMAND" --no-depth
cat >> "$work/launch.yaml" <<YAML
  # env execs the driver, so the pid launch reports is the driver's.
  - {name: sensor_driver, command: [env, "FAKENECT_PATH=$work/dump", "LD_LIBRARY_PATH=$fakenect_lib",
     $build/sensor_driver/poleguard_sensor_driver, -c, $work/sensor_driver.yaml]}
YAML
"$build/launch/poleguard_launch" "$work/launch.yaml" > "$work/launch.log" 2>&1 &
launch_pid=$!
sleep 7
pid=$(pid_of sensor_driver)
[ "$(cat /proc/"$pid"/comm)" = poleguard_senso ] || fail "pid $pid is not the sensor driver: $(cat /proc/"$pid"/comm)"
at=$(date +%s%6N)
kill -KILL "$pid"
sleep 6.5
kill -INT "$launch_pid"
wait "$launch_pid" || fail "poleguard_launch exited with an error"
cat "$work/launch.log"
# 0.3 s to a zero command, 0.4 s braking from 0.2 m/s at the emulator's 0.6 m/s^2, a frame.
"$build/tests/poleguard_check_fault_stop" "$work/bus.lcmlog" "$at" 0.75 6.5 0.3 ||
  { tail -n 20 "$work"/logs/*.log; fail "after killing sensor_driver the robot did not stop in time, or did not drive on"; }
echo "kill test: the robot stopped when the sensor source was killed and drove on after its restart"

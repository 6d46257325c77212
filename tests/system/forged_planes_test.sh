#!/usr/bin/env bash
# Nobody without the bus key moves the robot's floor. The stack as on the robot under poleguard_launch
# in real time, the detector with its plane file and --plane-from-bus, a crate 0.3 m high ahead,
# while others publish GROUND_PLANE: unsigned with the floor raised 0.3 m (the crate would vanish into
# it), with a key of its own and the normal flipped, and signed with the bus key but implausible
# (flipped; 3 m up), each under a sender name of its own (one name, and the detector would refuse all
# but the newest session's as replays, never judging the plane). Every one is refused and counted by
# the detector (exactly as many as were sent), each signed one for the reason its plane is wrong,
# the robot avoids the crate; one signed, plausible plane is taken. Then plane files whose normal
# points down, or is tilted 60 degrees, stop the detector at start with the reason.
#   forged_planes_test.sh BUILD_DIR
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
build=$1
cat > "$work/world.yaml" <<YAML
name: low_crate_ahead
description: a crate 0.3 m high, 2.5 m ahead of the robot in a room
room: {min: [-1.0, -3.0], max: [8.0, 3.0]}
robot_start: [0.0, 0.0, 0.0]
boxes:
  - {min: [2.5, -0.3, 0.0], max: [3.1, 0.3, 0.3]}
YAML
send_plane=$build/tools/poleguard_send_plane
write_stack_launch "$build" "$work/world.yaml" 8113 1.0 "SIM_TRUTH|VELOCITY_COMMAND|PROCESS_STATUS"
sed -i "s|--plane, $work/plane.yaml\]|--plane, $work/plane.yaml, --plane-from-bus]|" "$work/launch.yaml"
grep -q -- "--plane-from-bus" "$work/launch.yaml" || fail "the detector's command line was not found"
# The forgers start once the detector listens (2 s on), so that all they send is counted.
cat >> "$work/launch.yaml" <<YAML
  - {name: forger_raised, restart: false, command: [sh, -c, "sleep 2 && exec $send_plane $work/plane.yaml --sign none --raise-m 0.3 --rate 10 --duration 3600"]}
  - {name: forger_flipped, restart: false, command: [sh, -c, "sleep 2 && exec $send_plane $work/plane.yaml --sign own-key --flip --rate 10 --duration 3600"]}
  - {name: signed_flipped, restart: false, command: [sh, -c, "sleep 2 && exec $send_plane $work/plane.yaml --sender signed_flipped --flip --rate 2 --duration 3600"]}
  - {name: signed_high, restart: false, command: [sh, -c, "sleep 2 && exec $send_plane $work/plane.yaml --sender signed_high --raise-m -3.0 --rate 2 --duration 3600"]}
YAML
"$build/launch/poleguard_launch" "$work/launch.yaml" > "$work/launch.log" 2>&1 &
launch_pid=$!
sleep 6
"$send_plane" "$work/plane.yaml" > "$work/genuine.log"  # one signed, plausible plane: taken
sleep 14
# The forgers first, then a status report later the stack: what they sent is all counted by then.
for forger in forger_raised forger_flipped signed_flipped signed_high; do kill -TERM "$(pid_of "$forger")"; done
sleep 1.5
stop_launch_unrestarted "$launch_pid"
total=0
for forger in forger_raised forger_flipped signed_flipped signed_high; do
  n=$(grep -o "sent [0-9]*" "$work/logs/$forger.log" | grep -o "[0-9]*")
  echo "$forger: $n planes"
  [ "$n" -gt 10 ] || fail "$forger sent too little"
  total=$((total + n))
done
"$build/tests/poleguard_check_status" "$work/bus.lcmlog" "detector.rejected == $total" ||
  fail "the detector did not refuse and count every forged or implausible plane"
updates=$(grep -c "ground plane updated" "$work/logs/detector.log" || true)
[ "$updates" -eq 1 ] || fail "the detector took $updates planes from the bus, not the one signed and plausible"
grep -q "signed by 'send_plane'" "$work/logs/detector.log" || fail "the genuine plane's signer is not named"
grep -q "from 'signed_flipped' rejected as implausible: the floor normal is .*: it points down" "$work/logs/detector.log" ||
  fail "the signed flipped plane was not refused for pointing down"
grep -q "from 'signed_high' rejected as implausible: camera height 3\.[0-9]* m is outside" "$work/logs/detector.log" ||
  fail "the signed plane 3 m up was not refused for its height"
"$build/tools/poleguard_scenario_report" --world "$work/world.yaml" --log "$work/bus.lcmlog" --output-dir "$work/report" \
  --require-no-collisions --min-distance-m 1.5 || fail "the robot touched the crate or did not drive"

# Plane files no floor could be: refused at start, naming why.
awk '/^normal:/ { gsub(/[\[\],]/, " "); printf "normal: [%s, %s, %s]\n", -$2, -$3, -$4; next } { print }' \
  "$work/plane.yaml" > "$work/flipped.yaml"
awk '/^normal:/ { gsub(/[\[\],]/, " "); c = cos(60 * 3.14159265358979 / 180); s = sin(60 * 3.14159265358979 / 180)
  printf "normal: [%.9f, %.9f, %s]\n", $2 * c - $3 * s, $2 * s + $3 * c, $4; next } { print }' \
  "$work/plane.yaml" > "$work/tilted.yaml"
cp "$work/plane_mask.png" "$work/flipped_mask.png"
cp "$work/plane_mask.png" "$work/tilted_mask.png"
sed -i 's/plane_mask.png/flipped_mask.png/' "$work/flipped.yaml"
sed -i 's/plane_mask.png/tilted_mask.png/' "$work/tilted.yaml"
for bad in flipped:"it points down" tilted:"deg from the expected up direction"; do
  name=${bad%%:*} reason=${bad#*:}
  status=0
  "$build/detector/poleguard_detector" --plane "$work/$name.yaml" > "$work/$name.log" 2>&1 || status=$?
  cat "$work/$name.log"
  [ "$status" -eq 2 ] || fail "the detector started on the $name plane (exit $status)"
  grep -q "is implausible: .*$reason" "$work/$name.log" || fail "no reason given for the $name plane"
done
echo "forged planes: all $total refused and counted, one genuine taken, no collision; flipped and tilted plane files refused"

#!/usr/bin/env bash
# `cmake --install` into a temporary prefix installs the processes and tools, the configs, worlds,
# the Java jar and poleguard_lcm_spy, the systemd unit and the udev rule; the simulated stack runs
# from there (the installed launch_sim.yaml, from /, its logs under $HOME/.local/state/poleguard).
# `cpack -G DEB` makes a .deb holding the same under /usr, its unit naming /usr/bin.
#   install_test.sh BUILD_DIR
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
build=$1
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log" || { cat "$work/install.log"; fail "cmake --install failed"; }
for file in bin/poleguard_launch bin/poleguard_simulator bin/poleguard_sensor_driver bin/poleguard_base_driver \
  bin/poleguard_detector bin/poleguard_controller bin/poleguard_calibrate bin/poleguard_viewer bin/poleguard_teleop \
  bin/poleguard_logplayer bin/poleguard_status bin/poleguard_log_summary bin/poleguard_keygen bin/poleguard_lcm_spy \
  share/poleguard/config/launch_robot.yaml share/poleguard/config/launch_sim.yaml share/poleguard/config/controller.yaml \
  share/poleguard/worlds/open_room.yaml share/poleguard/java/poleguard_lcmtypes_java.jar \
  lib/systemd/system/poleguard.service lib/udev/rules.d/60-poleguard-kinect.rules; do
  [ -s "$prefix/$file" ] || fail "cmake --install left out $file"
done
grep -q "^ExecStart=$prefix/bin/poleguard_launch $prefix/share/poleguard/config/launch_robot.yaml " \
  "$prefix/lib/systemd/system/poleguard.service" || fail "the unit does not run the installed launch_robot.yaml"
grep -q 'ATTR{idVendor}=="045e", ATTR{idProduct}=="02ae", MODE="0660", GROUP="plugdev"' \
  "$prefix/lib/udev/rules.d/60-poleguard-kinect.rules" || fail "the udev rule does not open the Kinect's camera to plugdev"
if grep -q "build/" "$prefix/share/poleguard/config/"launch_*.yaml; then fail "an installed launch file names the build tree"; fi
# systemd finds nothing wrong with the unit (its programs there, its keys known).
systemd-analyze verify "$prefix/lib/systemd/system/poleguard.service" > "$work/verify.log" 2>&1 ||
  { cat "$work/verify.log"; fail "systemd-analyze verify refused the unit"; }
# poleguard_lcm_spy gives lcm-spy the installed jar (an lcm-spy of the test's own says its CLASSPATH).
mkdir -p "$work/fakebin"
printf '#!/bin/sh\necho "$CLASSPATH"\n' > "$work/fakebin/lcm-spy"
chmod +x "$work/fakebin/lcm-spy"
classpath=$(PATH=$work/fakebin:$PATH "$prefix/bin/poleguard_lcm_spy")
jar=${classpath%%:*}
[ -f "$jar" ] && [ "$(realpath "$jar")" = "$(realpath "$prefix/share/poleguard/java/poleguard_lcmtypes_java.jar")" ] ||
  fail "poleguard_lcm_spy gave lcm-spy the CLASSPATH '$classpath'"

echo "--- the simulated stack from the prefix"
mkdir -p "$work/home"
(cd / && HOME=$work/home exec "$prefix/bin/poleguard_launch" "$prefix/share/poleguard/config/launch_sim.yaml" \
  --table on --table-every-s 1) > "$work/launch.log" 2>&1 &
launch_pid=$!
wait_for_launch_line "^controller  *running .* running " || { cat "$work/launch.log"; fail "the installed stack did not run"; }
sleep 2
kill -INT "$launch_pid"
wait "$launch_pid" || { cat "$work/launch.log"; fail "the installed launcher exited with an error"; }
awk '$1 == "controller" && $5 == "running" && $10 + 0 > 5 { ok = 1 } END { exit ok ? 0 : 1 }' "$work/launch.log" ||
  { cat "$work/launch.log"; fail "the installed controller did not publish"; }
[ -s "$work/home/.local/state/poleguard/controller.log" ] || fail "the installed stack's logs are not under \$HOME/.local/state/poleguard"
if grep -q "again" "$work/launch.log"; then cat "$work/launch.log"; fail "a process of the installed stack was restarted"; fi

echo "--- the .deb"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/package" > "$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; fail "cpack failed"; }
deb=$(ls "$work"/package/poleguard_*.deb)
dpkg-deb -I "$deb" > "$work/control.txt"
grep -q "^ Depends: .*liblcm" "$work/control.txt" || { cat "$work/control.txt"; fail "the .deb does not depend on LCM"; }
dpkg-deb -x "$deb" "$work/unpacked"
for file in usr/bin/poleguard_launch usr/share/poleguard/config/launch_sim.yaml usr/share/poleguard/java/poleguard_lcmtypes_java.jar \
  usr/lib/udev/rules.d/60-poleguard-kinect.rules; do
  [ -s "$work/unpacked/$file" ] || fail "the .deb holds no $file"
done
grep -q "^ExecStart=/usr/bin/poleguard_launch /usr/share/poleguard/config/launch_robot.yaml " \
  "$work/unpacked/usr/lib/systemd/system/poleguard.service" || fail "the .deb's unit does not name /usr/bin"
echo "install: $(find "$prefix" -type f | wc -l) files into the prefix, the simulated stack ran from it;" \
  "$(basename "$deb"), $(stat -c %s "$deb") bytes"

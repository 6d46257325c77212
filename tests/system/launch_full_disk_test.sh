#!/usr/bin/env bash
# A full disk under poleguard_launch's recording: the stack records DEPTH into a 3 MB tmpfs (a mount
# namespace of the test's own). lcm-logger fails when it is full; the launcher says so (with the free
# space), keeps the robot's stack running (the controller still publishing, as poleguard_status
# says), and does not restart the recorder onto the full disk; the recording stays as it was written.
#   launch_full_disk_test.sh BUILD_DIR
set -euo pipefail
if [ "${POLEGUARD_PRIVATE_MOUNTS:-}" != 1 ]; then
  export POLEGUARD_PRIVATE_MOUNTS=1
  if [ "$(id -u)" -eq 0 ]; then exec unshare --mount --propagation private -- "$0" "$@"; fi
  exec unshare --map-root-user --mount --propagation private -- "$0" "$@"
fi
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
build=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$work/disk"
mount -t tmpfs -o size=3m tmpfs "$work/disk"
trap 'umount "$work/disk"; cleanup' EXIT
write_stack_launch "$build" "$root/worlds/open_room.yaml" 8123 0.5 "DEPTH|SIM_TRUTH|VELOCITY_COMMAND"
sed -i "s|file: $work/bus.lcmlog|file: $work/disk/bus.lcmlog|" "$work/launch.yaml"
grep -q "$work/disk/bus.lcmlog" "$work/launch.yaml" || fail "could not move the recording onto the small disk"
"$build/launch/poleguard_launch" "$work/launch.yaml" > "$work/launch.log" 2>&1 &
launch_pid=$!
wait_for_launch_line "recording stopped" || { cat "$work/launch.log"; fail "the full disk was not said"; }
first_size=$(stat -c %s "$work/disk/bus.lcmlog")
sleep 4
kill -0 "$launch_pid" || { cat "$work/launch.log"; fail "the launcher died with the disk full"; }
"$build/tools/poleguard_status" --listen-s 2 > "$work/status.txt" || true
kill -INT "$launch_pid"
status=0
wait "$launch_pid" || status=$?
cat "$work/launch.log"
cat "$work/status.txt"
[ "$status" -eq 0 ] || fail "the launcher exited with $status"
grep -q "recording stopped: lcm-logger exited with 1 (.*No space left on device.*; [0-9]* KB free on its disk); the stack goes on" \
  "$work/launch.log" || fail "the full disk was not said as such"
if grep -q "stopping the stack\|controller.*again\|detector.*again" "$work/launch.log"; then
  fail "the full disk stopped or restarted the robot's stack"
fi
# poleguard_status: PROCESS STATE HEARD ("0.2 s ago": $3-$5) RX/S TX/S ...: the controller's TX/S is $7.
awk '$1 == "controller" && $2 == "running" && $7 + 0 > 5 { ok = 1 } END { exit ok ? 0 : 1 }' "$work/status.txt" ||
  fail "the controller was not publishing with the disk full"
[ "$(stat -c %s "$work/disk/bus.lcmlog")" -eq "$first_size" ] && [ "$first_size" -gt 100000 ] ||
  fail "the first recording changed or is empty ($first_size bytes, now $(stat -c %s "$work/disk/bus.lcmlog"))"
grep -q "the disk of $work/disk/bus.lcmlog is full: no more recording" "$work/launch.log" ||
  fail "the recorder's end on a full disk was not said"
if grep -q "lcm-logger started (pid [0-9]*, again)" "$work/launch.log"; then fail "the recorder was restarted onto a full disk"; fi
echo "full disk: said, the recorder left down, the stack drove on, the first recording kept at $first_size bytes"

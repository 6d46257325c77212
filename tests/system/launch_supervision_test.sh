#!/usr/bin/env bash
# poleguard_launch's children never outlive it, and what cannot start is said, not retried:
#  - a restart after the log folder was removed makes it again;
#  - SIGHUP (the ssh session gone), SIGTERM, a closed output (`| head`: SIGPIPE) and SIGKILL of the launcher
#    itself (the children's parent-death signal) each leave no process of the stack running;
#  - a process with a config error is not restarted: the launcher prints its log's last lines and
#    stops the stack (exit 2); a missing program or config file is found before anything starts;
#  - the shipped config/launch_sim.yaml runs from another folder (paths from its root), prints the
#    status table, and records the bus with DEPTH (zstd, replayed into a detector: every frame
#    answered) into a new file each start; poleguard_status
#    lists every process from its PROCESS_STATUS (and exits 1 when nobody reports).
#   launch_supervision_test.sh BUILD_DIR
set -euo pipefail
source "$(dirname "$0")/../../scripts/private_bus.sh" "$@"
source "$(dirname "$0")/lib.sh"
build=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
world=$root/worlds/open_room.yaml

# started_pids LOG: every pid the launcher said it started.
started_pids() { grep -o 'started (pid [0-9]*' "$1" | grep -o '[0-9]*$'; }
# expect_none_left LOG WHAT: within 5 s no process the launcher started is alive.
expect_none_left() {
  for _ in $(seq 50); do
    local alive=0
    for pid in $(started_pids "$1"); do kill -0 "$pid" 2> /dev/null && alive=1; done
    [ "$alive" -eq 0 ] && return 0
    sleep 0.1
  done
  cat "$1"
  fail "$2: processes of the stack outlived the launcher"
}

write_stack_launch "$build" "$world" 8121 1.0 "SIM_TRUTH|VELOCITY_COMMAND"

echo "--- SIGHUP"
"$build/launch/poleguard_launch" "$work/launch.yaml" > "$work/launch.log" 2>&1 &
launch_pid=$!
wait_for_launch_line "controller started (pid" || { cat "$work/launch.log"; fail "the stack did not start"; }
# The log folder removed under it, then a crash: the restart makes the folder again.
rm -rf "$work/logs"
kill -KILL "$(pid_of controller)"
wait_for_launch_line "controller started (pid [0-9]*, again)" || { cat "$work/launch.log"; fail "no restart without the log folder"; }
[ -f "$work/logs/controller.log" ] || fail "the restart did not make the log folder again"
kill -HUP "$launch_pid"
status=0
wait "$launch_pid" || status=$?
[ "$status" -eq 0 ] || { cat "$work/launch.log"; fail "SIGHUP: the launcher exited with $status, not as on Ctrl-C"; }
grep -q "stopping" "$work/launch.log" || fail "SIGHUP: the launcher did not stop the stack"
expect_none_left "$work/launch.log" SIGHUP

echo "--- a closed output (SIGPIPE)"
# The launcher's output into a reader that goes away once the controller is up: the launcher's next
# line gets SIGPIPE, taken as Ctrl-C. Its own log still has every line.
( "$build/launch/poleguard_launch" "$work/launch.yaml" --table on --table-every-s 0.5 2>&1 || echo "exit $?" > "$work/pipe_status" ) |
  { grep -m 1 -q "controller started (pid" || true; } &
reader=$!
wait "$reader"
for _ in $(seq 100); do [ -s "$work/pipe_status" ] || grep -q "stopping" "$work/logs/launch.log" && break; sleep 0.1; done
cp "$work/logs/launch.log" "$work/pipe.log"
grep -q "stopping" "$work/pipe.log" || { cat "$work/pipe.log"; fail "SIGPIPE: the launcher did not stop the stack"; }
expect_none_left "$work/pipe.log" SIGPIPE

echo "--- SIGTERM"
"$build/launch/poleguard_launch" "$work/launch.yaml" > "$work/launch.log" 2>&1 &
launch_pid=$!
wait_for_launch_line "controller started (pid" || { cat "$work/launch.log"; fail "the stack did not start"; }
kill -TERM "$launch_pid"
status=0
wait "$launch_pid" || status=$?
[ "$status" -eq 0 ] && grep -q "stopping" "$work/launch.log" || { cat "$work/launch.log"; fail "SIGTERM: exit $status, not as on Ctrl-C"; }
expect_none_left "$work/launch.log" SIGTERM

echo "--- SIGKILL of the launcher"
"$build/launch/poleguard_launch" "$work/launch.yaml" > "$work/launch.log" 2>&1 &
launch_pid=$!
wait_for_launch_line "controller started (pid" || { cat "$work/launch.log"; fail "the stack did not start"; }
kill -KILL "$launch_pid"
wait "$launch_pid" || true
expect_none_left "$work/launch.log" "SIGKILL (parent-death signal)"

echo "--- a config error is not restarted"
printf 'no_such_key: 1\n' > "$work/bad_controller.yaml"
sed -i "s|poleguard_controller\]|poleguard_controller, -c, $work/bad_controller.yaml]|" "$work/launch.yaml"
status=0
timeout 60 "$build/launch/poleguard_launch" "$work/launch.yaml" > "$work/launch.log" 2>&1 || status=$?
cat "$work/launch.log"
[ "$status" -eq 2 ] || fail "a config error: the launcher exited with $status, not 2"
grep -q "controller exited with 2 before it ran: a config or usage error, not restarted" "$work/launch.log" ||
  fail "the refusal was not said"
grep -q "| .*no_such_key" "$work/launch.log" || fail "the controller's log lines (naming the key) were not printed"
if grep -q "again" "$work/launch.log"; then fail "the controller was restarted"; fi
expect_none_left "$work/launch.log" "a config error"

echo "--- a missing program and config, before anything starts"
sed -i "s|$work/bad_controller.yaml|$work/absent.yaml|; s|poleguard_detector,|poleguard_detektor,|" "$work/launch.yaml"
status=0
"$build/launch/poleguard_launch" "$work/launch.yaml" > "$work/launch.log" 2>&1 || status=$?
cat "$work/launch.log"
[ "$status" -eq 2 ] || fail "missing files: the launcher exited with $status, not 2"
grep -q "detector: the program .*poleguard_detektor does not exist" "$work/launch.log" || fail "the missing program was not named"
grep -q "controller: $work/absent.yaml does not exist" "$work/launch.log" || fail "the missing config was not named"
if grep -q "started (pid" "$work/launch.log"; then fail "something was started"; fi

echo "--- the shipped config/launch_sim.yaml from another folder, recording"
# The project as installed beside its build: config/ (the shipped launch file), worlds/, build/.
project=$work/project
mkdir -p "$project"
cp -r "$root/config" "$project/config"
ln -s "$root/worlds" "$project/worlds"
ln -s "$build" "$project/build"
run_shipped() {
  (cd / && exec "$build/launch/poleguard_launch" "$project/config/launch_sim.yaml" --record --table on --table-every-s 1) \
    > "$work/shipped.log" 2>&1 &
  launch_pid=$!
  for _ in $(seq 300); do
    grep -q "^controller  *running .* running " "$work/shipped.log" && break
    sleep 0.1
  done
  "$build/tools/poleguard_status" --listen-s 2 > "$work/status.txt" || true
  kill -INT "$launch_pid"
  wait "$launch_pid" || { cat "$work/shipped.log"; fail "the shipped launch file: the launcher exited with an error"; }
}
run_shipped
cat "$work/shipped.log"
# The table: every process running, the controller's own report with its publishing rate ($10: HEARD,
# "0.9 s ago", takes $6 to $8).
awk '$1 == "controller" && $2 == "running" && $5 == "running" && $10 + 0 > 5 { ok = 1 } END { exit ok ? 0 : 1 }' \
  "$work/shipped.log" || fail "the status table never showed the controller running and publishing"
for name in lcm-logger calibration simulator base_driver detector; do
  grep -q "^$name " "$work/shipped.log" || fail "the status table has no row for $name"
done
# poleguard_status, as from any host on the bus: every process's own report.
cat "$work/status.txt"
for name in launch simulator base_driver detector controller; do
  grep -q "^$name  *[a-z_]* " "$work/status.txt" || fail "poleguard_status did not list $name"
done
status=0
"$build/tools/poleguard_status" --listen-s 1.5 > "$work/status.txt" || status=$?
[ "$status" -eq 1 ] && grep -q "no PROCESS_STATUS heard" "$work/status.txt" ||
  fail "poleguard_status with nobody on the bus: exit $status, $(cat "$work/status.txt")"
[ -s "$project/out/launch/controller.log" ] && [ -s "$project/out/launch/launch.log" ] ||
  fail "the logs are not in the launch file's root's out/launch"
first=$project/out/launch/bus.lcmlog
"$build/tools/poleguard_log_summary" "$first" > "$work/summary.txt"
cat "$work/summary.txt"
depth=$(awk '$1 == "DEPTH" { print $3 }' "$work/summary.txt")
zstd=$(awk '$1 == "DEPTH" && $8 == "zstd" { print $9 }' "$work/summary.txt")
[ "${depth:-0}" -gt 10 ] || fail "the recording holds ${depth:-no} DEPTH frames"
[ "$zstd" = "$depth" ] || fail "of $depth recorded DEPTH frames, ${zstd:-none} are zstd-compressed"
"$build/tools/poleguard_log_summary" "$first" --csv VELOCITY_COMMAND > "$work/commands.csv"
head -n 1 "$work/commands.csv" | grep -q "^log_utime,utime,seq,linear_mps,angular_radps,reason," ||
  fail "the CSV export has no header"
[ "$(wc -l < "$work/commands.csv")" -gt 10 ] || fail "the CSV export has $(wc -l < "$work/commands.csv") lines"
# What replay needs: the recording's DEPTH replayed in lockstep into a detector with the run's plane,
# every frame answered.
"$build/detector/poleguard_detector" --plane "$project/out/launch/plane.yaml" > "$work/replay_detector.log" 2>&1 &
detector_pid=$!
sleep 0.5
"$build/logplayer/poleguard_logplayer" -q --lockstep --channels DEPTH "$first" > "$work/replay.log" 2>&1 ||
  { cat "$work/replay.log"; fail "the recording's replay failed"; }
stop_process "$detector_pid" detector "$work/replay_detector.log"
grep -q "sent $depth messages .*, 0 frames unanswered" "$work/replay.log" ||
  { cat "$work/replay.log"; fail "the recording's DEPTH did not replay into a detector"; }
size=$(stat -c %s "$first")
run_shipped
[ -s "$project/out/launch/bus-1.lcmlog" ] || fail "the second start did not record into a new file"
[ "$(stat -c %s "$first")" -eq "$size" ] || fail "the second start changed the first recording"
echo "launch supervision: SIGHUP, SIGTERM, SIGPIPE and SIGKILL leave nothing running; a config error stops the stack with its reason;" \
  "missing files are named before a start; the shipped launch file runs from / and records $depth DEPTH frames (replayed into a detector, all answered), a new file each start"

#!/usr/bin/env bash
# One closed-loop run of the whole stack on a private LCM bus: the simulator, the detector and the
# controller as separate processes, recorded by lcm-logger, then summarised with pictures.
#   scripts/run_scenario.sh --world worlds/open_room.yaml [--seed 1] [--profile normal|high_speed]
#       [--duration-s 60] [--mode lockstep|realtime] [--out out/scenario/NAME] [--no-poles]
#       [--no-blind-rule] [--no-drop-cells] [--drop-depth SHARE] [--bad-input RATE] [--controller shipped|paper]
#       [--operator-script FILE (guard mode: the controller follows its requests; with a goal, goal mode)]
#       [--snapshot-window FROM_S TO_S | --no-snapshots] [--row-csv FILE --row-prefix FIELDS]
#       [report checks: --require-no-collisions --require-collisions --require-first-hit WHAT --min-distance-m X ...]
# Expects a built tree (scripts/build.sh); POLEGUARD_BUILD_DIR chooses it. POLEGUARD_CONTROLLER_EXTRA
# (YAML lines) is added to the controller's config, to try a key: "stop_distance_m: 0.4"; POLEGUARD_DETECTOR_EXTRA
# likewise to the detector's. POLEGUARD_LOG_LOCAL_MAP=1 records LOCAL_MAP (about 25 KB a frame) and BASE_STATE too.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
for arg in "$@"; do
  case "$arg" in -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
done
source "$root/scripts/private_bus.sh" "$@"
build=${POLEGUARD_BUILD_DIR:-$root/build}

world="" seed=1 profile=normal duration=60 mode=lockstep out="" poles=true blind_ratio=0.4 drop=0 bad_rate=0
drop_cells=""
controller=shipped snapshot_from="" snapshot_to="" operator_script=""
checks=()
while [ $# -gt 0 ]; do
  case "$1" in
    --world) world=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --profile) profile=$2; shift 2 ;;
    --duration-s) duration=$2; shift 2 ;;
    --mode) mode=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --no-poles) poles=false; shift ;;
    --no-blind-rule) blind_ratio=1.0; shift ;;
    # Ablation: no cell gets that many drop points, so the grid holds no DROP cell.
    --no-drop-cells) drop_cells="min_drop_points: 100000"; shift ;;
    --drop-depth) drop=$2; shift 2 ;;
    --bad-input) bad_rate=$2; shift 2 ;;
    --controller) controller=$2; shift 2 ;;
    --operator-script) operator_script=$(realpath "$2"); shift 2 ;;
    --snapshot-window) snapshot_from=$2; snapshot_to=$3; shift 3 ;;
    --no-snapshots) snapshot_from=none; shift ;;
    --row-csv|--row-prefix) checks+=("$1" "$2"); shift 2 ;;
    --require-no-collisions|--require-collisions|--require-pass-under) checks+=("$1"); shift ;;
    --min-distance-m|--min-moving-share|--require-first-hit|--min-made-good-m|--max-made-good-m|--require-goal|--goal-within-s) checks+=("$1" "$2"); shift 2 ;;
    *) echo "run_scenario.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -n "$world" ] || { echo "run_scenario.sh: --world is required" >&2; exit 2; }
name=$(basename "${world%.yaml}" | tr ':' '_')
[ -n "$out" ] || out=$root/out/scenario/$name-$profile-seed$seed
out=$(realpath -m "$out")
# DIR is emptied first, but only if it is new, empty, or a scenario run's (its marker, or the
# calibration log and recording that every run leaves): a user's folder is never deleted.
if [ -d "$out" ] && [ -n "$(ls -A "$out")" ] && [ ! -e "$out/.poleguard_scenario" ] &&
   ! { [ -e "$out/calibration.log" ] && [ -e "$out/run.lcmlog" ]; }; then
  echo "run_scenario.sh: --out $out holds files that are not a scenario run's; give a new or empty folder" >&2
  exit 2
fi
[ ! -e "$out" ] || [ -d "$out" ] || { echo "run_scenario.sh: --out $out is a file, not a folder" >&2; exit 2; }
rm -rf "$out"
mkdir -p "$out/snapshots"
touch "$out/.poleguard_scenario"

# The paper's system exactly, beside the shipped one (the sweep's baseline): the detector's grid of
# 12.5 cm and a pole from every invalid pixel; the box as wide as the robot, v = c1 d, no minimum turn,
# the turn side from the box alone, no turn kept after a blind spot, no memory, no map and no guard.
paper_keys=""
detector_paper_keys=""
case "$controller" in
  shipped) ;;
  paper)
    paper_keys=$'box: {y_min_m: -0.25, y_max_m: 0.25}\nstop_distance_m: 0.0\nmin_avoid_angular_radps: 0.0\nturn_side_look_m: 0.0\nblind_turn_min_rad: 0.0\nguard_sweep: false\nlocal_map: {enabled: false}'
    detector_paper_keys=$'grid: {cell_size_m: 0.125}\npole_min_block_px: 1' ;;
  *) echo "run_scenario.sh: --controller is shipped or paper, not $controller" >&2; exit 2 ;;
esac
# What differs from the shipped configs: the plane file, the ablation switches, the message clock.
# DEPTH goes on a bus of its own (another port of the private network): its 614 KB frames then
# reach the detector alone, not the controller and the logger too (a third of a frame's time).
depth_url="udpm://239.255.76.67:7668?ttl=0&recv_buf_size=8388608"
cat > "$out/detector.yaml" <<YAML
plane_file: $out/plane.yaml
infinite_poles: $poles
$drop_cells
depth_lcm_url: "$depth_url"
$detector_paper_keys
${POLEGUARD_DETECTOR_EXTRA:-}
YAML
printf 'depth_lcm_url: "%s"\nsensor: {render_threads: %s}\n' "$depth_url" "${POLEGUARD_RENDER_THREADS:-2}" > "$out/simulator.yaml"
clock=message
[ "$mode" = lockstep ] || clock=wall
control_mode=wander
operator=()
if [ -n "$operator_script" ]; then
  control_mode=guard
  grep -q '^goal:' "$operator_script" && control_mode=goal
  operator=(--operator-script "$operator_script")
fi
cat > "$out/controller.yaml" <<YAML
profile: $profile
mode: $control_mode
blind_invalid_ratio: $blind_ratio
clock: $clock
$paper_keys
${POLEGUARD_CONTROLLER_EXTRA:-}
YAML

"$build/simulator/poleguard_simulator" --world "$world" --seed "$seed" --write-calibration "$out/plane.yaml" \
  > "$out/calibration.log" 2>&1 || { cat "$out/calibration.log"; exit 1; }

# The private bus's own key (unless the caller made one): the controller signs, the simulator checks.
key_dir=$(mktemp -d)
[ -n "${POLEGUARD_KEY_FILE:-}" ] || new_bus_key "$build/tools/poleguard_keygen" "$key_dir"
pids=()
stop_all() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$key_dir"
}
trap stop_all EXIT
logged='SIM_TRUTH|VELOCITY_COMMAND|VELOCITY_REQUEST|GOAL|GOAL_STATUS|DEPTH_VALIDITY|OBSTACLE_GRID|PROCESS_STATUS'
[ "${POLEGUARD_LOG_LOCAL_MAP:-0}" = 1 ] && logged="$logged|LOCAL_MAP|BASE_STATE"
lcm-logger -q -c "$logged" -f "$out/run.lcmlog" &
pids+=($!)
"$build/detector/poleguard_detector" -c "$out/detector.yaml" > "$out/detector.log" 2>&1 &
pids+=($!)
"$build/controller/poleguard_controller" -c "$out/controller.yaml" > "$out/controller.log" 2>&1 &
pids+=($!)
if [ "$bad_rate" != 0 ]; then  # bad messages on every channel, throughout
  "$build/tools/poleguard_bad_input" --rate "$bad_rate" --duration 3600 --seed "$seed" --depth-lcm-url "$depth_url" \
    > "$out/bad_input.log" 2>&1 &
  pids+=($!)
fi
sleep 0.5
for pid in "${pids[@]}"; do
  kill -0 "$pid" 2>/dev/null || { echo "a process of the stack did not start:"; cat "$out"/detector.log "$out"/controller.log; exit 1; }
done
status=0
snapshots=(--snapshot-every-s "$(awk -v d="$duration" 'BEGIN { print (d > 12 ? d / 6 : 2) }')")
if [ "$snapshot_from" = none ]; then
  snapshots=(--snapshot-from-s "$duration" --snapshot-to-s 0)  # a window that holds no frame
elif [ -n "$snapshot_from" ]; then
  snapshots=(--snapshot-every-s 0.25 --snapshot-from-s "$snapshot_from" --snapshot-to-s "$snapshot_to")
fi
"$build/simulator/poleguard_simulator" -c "$out/simulator.yaml" --world "$world" --seed "$seed" --mode "$mode" \
  --duration-s "$duration" --drop-depth "$drop" "${operator[@]}" --snapshot-dir "$out/snapshots" "${snapshots[@]}" > "$out/simulator.log" 2>&1 || status=$?
sleep 0.3
stop_all
trap - EXIT
tail -n 1 "$out/simulator.log"
[ "$status" -eq 0 ] || { echo "the simulator exited with $status"; cat "$out/simulator.log" "$out/detector.log" "$out/controller.log"; exit 1; }
"$build/tools/poleguard_scenario_report" --world "$world" --log "$out/run.lcmlog" --output-dir "$out" \
  --plane "$out/plane.yaml" --snapshots "$out/snapshots" --title "$name, $profile, seed $seed" "${checks[@]}"
echo "pictures: $out/topdown.png $out/strip.png"

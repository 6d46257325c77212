#!/usr/bin/env bash
# One closed-loop run of the whole stack on a private LCM bus: the simulator, the detector and the
# controller as separate processes, recorded by lcm-logger, then summarised with pictures.
#   scripts/run_scenario.sh --world worlds/open_room.yaml [--seed 1] [--profile normal|high_speed]
#       [--duration-s 60] [--mode lockstep|realtime] [--out out/scenario/NAME] [--no-poles]
#       [--no-blind-rule] [--drop-depth SHARE] [--bad-input RATE]
#       [report checks: --require-no-collisions --require-collisions --require-first-hit WHAT --min-distance-m X ...]
# Expects a built tree (scripts/build.sh); POLEGUARD_BUILD_DIR chooses it. POLEGUARD_CONTROLLER_EXTRA
# (YAML lines) is added to the controller's config, to try a key: "stop_distance_m: 0.4".
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
source "$root/scripts/private_bus.sh" "$@"
build=${POLEGUARD_BUILD_DIR:-$root/build}

world="" seed=1 profile=normal duration=60 mode=lockstep out="" poles=true blind_ratio=0.4 drop=0 bad_rate=0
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
    --drop-depth) drop=$2; shift 2 ;;
    --bad-input) bad_rate=$2; shift 2 ;;
    --require-no-collisions|--require-collisions|--require-pass-under) checks+=("$1"); shift ;;
    --min-distance-m|--min-moving-share|--require-first-hit) checks+=("$1" "$2"); shift 2 ;;
    *) echo "run_scenario.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -n "$world" ] || { echo "run_scenario.sh: --world is required" >&2; exit 2; }
name=$(basename "${world%.yaml}" | tr ':' '_')
[ -n "$out" ] || out=$root/out/scenario/$name-$profile-seed$seed
out=$(realpath -m "$out")
rm -rf "$out"
mkdir -p "$out/snapshots"

# What differs from the shipped configs: the plane file, the ablation switches, the message clock.
cat > "$out/detector.yaml" <<YAML
plane_file: $out/plane.yaml
infinite_poles: $poles
YAML
clock=message
[ "$mode" = lockstep ] || clock=wall
cat > "$out/controller.yaml" <<YAML
profile: $profile
blind_invalid_ratio: $blind_ratio
clock: $clock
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
lcm-logger -q -c 'SIM_TRUTH|VELOCITY_COMMAND|DEPTH_VALIDITY|OBSTACLE_GRID|PROCESS_STATUS' -f "$out/run.lcmlog" &
pids+=($!)
"$build/detector/poleguard_detector" -c "$out/detector.yaml" > "$out/detector.log" 2>&1 &
pids+=($!)
"$build/controller/poleguard_controller" -c "$out/controller.yaml" > "$out/controller.log" 2>&1 &
pids+=($!)
if [ "$bad_rate" != 0 ]; then  # bad messages on every channel, throughout
  "$build/tools/poleguard_bad_input" --rate "$bad_rate" --duration 3600 --seed "$seed" > "$out/bad_input.log" 2>&1 &
  pids+=($!)
fi
sleep 0.5
for pid in "${pids[@]}"; do
  kill -0 "$pid" 2>/dev/null || { echo "a process of the stack did not start:"; cat "$out"/detector.log "$out"/controller.log; exit 1; }
done
status=0
"$build/simulator/poleguard_simulator" --world "$world" --seed "$seed" --mode "$mode" --duration-s "$duration" --drop-depth "$drop" \
  --snapshot-dir "$out/snapshots" --snapshot-every-s "$(awk -v d="$duration" 'BEGIN { print (d > 12 ? d / 6 : 2) }')" \
  > "$out/simulator.log" 2>&1 || status=$?
sleep 0.3
stop_all
trap - EXIT
tail -n 1 "$out/simulator.log"
[ "$status" -eq 0 ] || { echo "the simulator exited with $status"; cat "$out/simulator.log" "$out/detector.log" "$out/controller.log"; exit 1; }
"$build/tools/poleguard_scenario_report" --world "$world" --log "$out/run.lcmlog" --output-dir "$out" \
  --plane "$out/plane.yaml" --snapshots "$out/snapshots" --title "$name, $profile, seed $seed" "${checks[@]}"
echo "pictures: $out/topdown.png $out/strip.png"

#!/usr/bin/env bash
# The main job: the simulated robot wanders a built-in world for 60 simulated seconds, the whole
# stack as separate processes on a private LCM bus (lockstep); prints the run's summary and writes a
# top-down picture of the run and a strip of depth frames with their grids to out/demo/. Then the
# detector over the real frames of ../shared/data/real, pictures in out/demo/real/.
#   scripts/run_demo.sh [--world worlds/NAME.yaml | random:SEED] [--profile normal|high_speed] [--seed N]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${POLEGUARD_BUILD_DIR:-$root/build}
world=$root/worlds/specular_table.yaml profile=normal seed=1
while [ $# -gt 0 ]; do
  case "$1" in
    --world) world=$2; shift 2 ;;
    --profile) profile=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    *) echo "run_demo.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
"$root/scripts/build.sh"
POLEGUARD_BUILD_DIR=$build_dir "$root/scripts/run_scenario.sh" --world "$world" --profile "$profile" --seed "$seed" \
  --duration-s 60 --out "$root/out/demo"
"$build_dir/tools/poleguard_detector_demo" --output-dir "$root/out/demo/real" > "$root/out/demo/real_frames.txt"
echo "the detector on real frames: $root/out/demo/real_frames.txt, pictures in $root/out/demo/real/"

#!/usr/bin/env bash
# The main job: runs the detector over the real frames of ../shared/data/real and a synthetic scene,
# prints what it found and writes pictures to out/demo/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${POLEGUARD_BUILD_DIR:-$root/build}
"$root/scripts/build.sh"
"$build_dir/tools/poleguard_detector_demo" --output-dir "$root/out/demo"
echo "pictures: $root/out/demo/*.png"

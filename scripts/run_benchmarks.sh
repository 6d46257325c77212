#!/usr/bin/env bash
# The detector's per-frame benchmark (one thread): the fast core, the literal eq. 4-7 and one read of
# the frame, with medians and ratios.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${POLEGUARD_BUILD_DIR:-$root/build}
"$root/scripts/build.sh"
taskset -c 0 "$build_dir/bench/poleguard_detector_bench" "$@"
taskset -c 0 "$build_dir/bench/poleguard_renderer_bench"
taskset -c 0 "$build_dir/bench/poleguard_message_auth_bench"

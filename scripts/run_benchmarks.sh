#!/usr/bin/env bash
# The benchmarks, one thread each: the detector's per-frame core beside the literal eq. 4-7 and one
# read of the frame (medians and ratios), the simulator's renderer, message authentication, the
# controller's local map and motion check; then
# the whole stack in lockstep (scripts/measure_lockstep.sh).
#   scripts/run_benchmarks.sh [--check | --check-ratios] [benchmark arguments]
# --check: exit non-zero when a stated target is missed (the detector's 150 us, the renderer's
#   300 frames/s, the local map's 1 ms a frame, the log player within 3 ms (median) and 20 ms (worst)
#   of the log's clock, the lockstep stack's 20x real time), as absolute
#   times: for an idle machine.
# --check-ratios (CI): only the detector, as ratios of the fastest repetitions of one interleaved
#   run, which a loaded machine slows on both sides alike: at least 30 times the literal equations
#   and at most 16 reads of the frame (the target says 10; the read varies too much here: README).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${POLEGUARD_BUILD_DIR:-$root/build}
mode=""
case "${1:-}" in
  --check|--check-ratios) mode=$1; shift ;;
esac
"$root/scripts/build.sh"
if [ "$mode" = --check-ratios ]; then
  exec taskset -c 0 "$build_dir/bench/poleguard_detector_bench" --check=ratios "$@"
fi
status=0
taskset -c 0 "$build_dir/bench/poleguard_detector_bench" ${mode:+--check=absolute} "$@" || status=1
taskset -c 0 "$build_dir/bench/poleguard_renderer_bench" ${mode:+--check} || status=1
taskset -c 0 "$build_dir/bench/poleguard_message_auth_bench"
taskset -c 0 "$build_dir/bench/poleguard_local_map_bench" ${mode:+--check} || status=1
# How closely the log player keeps the log's clock (the strict figures the busy-machine test leaves out).
"$build_dir/bench/poleguard_logplayer_timing_bench" ${mode:+--check} || status=1
# The whole stack in lockstep (both cores): target >= 20x real time.
POLEGUARD_BUILD_DIR=$build_dir "$root/scripts/measure_lockstep.sh" ${mode:+--check} || status=1
exit "$status"

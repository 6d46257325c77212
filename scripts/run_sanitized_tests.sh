#!/usr/bin/env bash
# The whole test suite (unit, replay, system, scenario) under AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer, every process of every test: an optimised build with the sanitizers in
# build-sanitize/, every report written to a file, and the run fails if a test fails or any process,
# even one a test killed or whose exit status it ignored, left a report. The libFuzzer targets already
# run under both (fuzz.p2os_and_messages), so they are not built again here. Of the closed-loop
# scenarios (5x slower here) a representative subset runs: each world once, the normal and the
# high-speed profile each twice, the ablations, bad input and determinism; not the message-loss
# repeats, the sweep sample or the sweep's resume (a shell runner over scenario runs), which only run
# more of the same code (the plain pass runs them all). Guard mode's scenarios: each world at the
# normal profile, the person and the wall at high_speed too; goal mode's named goals, not its sample.
#   scripts/run_sanitized_tests.sh [ctest arguments]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${POLEGUARD_SANITIZE_BUILD_DIR:-$root/build-sanitize}
"$root/scripts/install_deps.sh"
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  # -O1 and line tables only, as the sanitizers' authors advise: half the compile time of -O2 -g,
  # stack traces with file and line.
  cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DPOLEGUARD_SANITIZE=ON -DPOLEGUARD_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$build_dir" -j"$(nproc)" -- --no-print-directory
reports="$build_dir/sanitizer-reports"
rm -rf "$reports"
mkdir -p "$reports"
export ASAN_OPTIONS="log_path=$reports/asan:detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="log_path=$reports/ubsan:print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/scripts/sanitizer_suppressions.txt:print_suppressions=0"
# Sanitized processes run several times slower and, two tests at a time on a shared machine, stall
# for hundreds of ms: the fault tests' time bounds (check_fault_stop) are doubled here; the plain
# pass checks them as stated.
export POLEGUARD_TIMING_SLACK=2
status=0
# Left out: the fuzzers (their own pass), sampled and dropped-depth scenarios (a representative subset
# runs), the sweep's resume, and packaging (the installed tree and the .deb: nothing to sanitize).
skip='^fuzz\.|^scenario\.lose_|^scenario\.sample\.|^scenario\.goal\.sample\.|^scenario\.guard\.(guard_clear|guard_corridor|specular_table)\.high_speed$|^system\.sweep_resumes_to_the_same_summary$|^system\.install_and_deb_run_the_stack$|^scenario\.(open_room\.high_speed|hanging_cables\.normal|bridges\.high_speed|specular_table\.normal|platform_edge\.normal)$'
(cd "$build_dir" && ctest --output-on-failure -j"$(nproc)" -E "$skip" "$@") || status=$?
if compgen -G "$reports/*" >/dev/null; then
  echo "FAILED: sanitizer reports:"
  for f in "$reports"/*; do
    echo "=== $f"
    head -n 60 "$f"
  done
  exit 1
fi
[ "$status" -eq 0 ] || { echo "FAILED: tests failed under the sanitizers"; exit "$status"; }
chosen="the whole suite"
[ $# -eq 0 ] || chosen="the tests chosen by '$*'"
echo "$chosen passed under AddressSanitizer and UndefinedBehaviorSanitizer, with no reports"

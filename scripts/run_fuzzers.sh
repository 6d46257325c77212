#!/usr/bin/env bash
# Builds the libFuzzer targets with clang in build-fuzz/ (every library they reach instrumented for
# coverage, AddressSanitizer and UndefinedBehaviorSanitizer; any report is fatal) and runs each from
# its committed seed corpus, fuzz/corpus/TARGET, for a bounded time:
#   scripts/run_fuzzers.sh [SECONDS_EACH]          (default 20; CI) -- the tree is never written to
#   scripts/run_fuzzers.sh --grow [SECONDS_EACH]   (default 600) -- then merges what was found into
#                                                  fuzz/corpus/TARGET, minimised: commit that
# Prints executions and coverage edges per target; exits non-zero on the first crash, leak, timeout
# or sanitizer report, with the input in build-fuzz/artefacts/TARGET.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
grow=false
if [ "${1:-}" = --grow ]; then
  grow=true
  shift
fi
seconds=${1:-$($grow && echo 600 || echo 20)}
build_dir=${POLEGUARD_FUZZ_BUILD_DIR:-$root/build-fuzz}
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DPOLEGUARD_BUILD_FUZZERS=ON -DPOLEGUARD_BUILD_TESTS=OFF -DPOLEGUARD_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$build_dir" -j"$(nproc)" --target poleguard_p2os_fuzz poleguard_messages_fuzz -- --no-print-directory >/dev/null
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
passed=0
failed=0
for target in p2os_fuzz messages_fuzz; do
  seeds="$root/fuzz/corpus/$target"
  [ -d "$seeds" ] || { echo "FAILED: no seed corpus $seeds"; exit 1; }
  # Found inputs go to a scratch corpus; the committed one is only read.
  found="$build_dir/corpus/$target"
  artefacts="$build_dir/artefacts/$target"
  rm -rf "$found"
  mkdir -p "$found" "$artefacts"
  echo "--- $target for $seconds s from $(ls "$seeds" | wc -l) committed inputs"
  status=0
  "$build_dir/fuzz/poleguard_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$artefacts/" "$found" "$seeds" >"$build_dir/$target.log" 2>&1 || status=$?
  executions=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$build_dir/$target.log" | tail -n 1 | grep -o '[0-9]*$' || echo 0)
  edges=$(grep -o 'cov: [0-9]*' "$build_dir/$target.log" | tail -n 1 | grep -o '[0-9]*$' || echo 0)
  echo "$target: $executions executions, $edges coverage edges"
  if [ "$status" -ne 0 ]; then
    grep -E 'ERROR|SUMMARY|runtime error|what\(\)|#[0-9]+ .*poleguard' "$build_dir/$target.log" | head -20
    echo "FAILED: $target (exit $status); the input is in $artefacts"
    failed=$((failed + 1))
    continue
  fi
  passed=$((passed + 1))
  if $grow; then
    merged=$(mktemp -d)
    "$build_dir/fuzz/poleguard_$target" -merge=1 "$merged" "$seeds" "$found" >"$build_dir/$target.merge.log" 2>&1
    rm -f "$seeds"/*
    cp "$merged"/* "$seeds"/
    rm -rf "$merged"
    echo "$target: fuzz/corpus/$target now $(ls "$seeds" | wc -l) inputs, $(du -sk --apparent-size "$seeds" | cut -f1) KB"
  fi
done
echo "fuzzers: $passed passed, $failed failed"
[ "$failed" -eq 0 ]

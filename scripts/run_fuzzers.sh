#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) in build-fuzz/ and runs each for a bounded
# time: run_fuzzers.sh [SECONDS_EACH] (default 20). Exits non-zero on the first crash or leak.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-20}
build_dir=${POLEGUARD_FUZZ_BUILD_DIR:-$root/build-fuzz}
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DPOLEGUARD_BUILD_FUZZERS=ON -DPOLEGUARD_BUILD_TESTS=OFF -DPOLEGUARD_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$build_dir" -j"$(nproc)" --target poleguard_p2os_fuzz poleguard_messages_fuzz -- --no-print-directory >/dev/null
passed=0
failed=0
for target in p2os_fuzz messages_fuzz; do
  corpus="$build_dir/corpus/$target"
  artefacts="$build_dir/artefacts/$target"
  mkdir -p "$corpus" "$artefacts"
  echo "--- $target for $seconds s"
  status=0
  "$build_dir/fuzz/poleguard_$target" -max_total_time="$seconds" -print_final_stats=1 \
    -artifact_prefix="$artefacts/" "$corpus" >"$build_dir/$target.log" 2>&1 || status=$?
  grep -E '^Done|stat::number_of_executed_units' "$build_dir/$target.log" || true
  if [ "$status" -ne 0 ]; then
    grep -E 'ERROR|SUMMARY|what\(\)|#[0-9]+ .*poleguard' "$build_dir/$target.log" | head -20
    echo "FAILED: $target (exit $status); the input is in $artefacts"
    failed=$((failed + 1))
  else
    passed=$((passed + 1))
  fi
done
echo "fuzzers: $passed passed, $failed failed"
[ "$failed" -eq 0 ]

#!/usr/bin/env bash
# Bad input on every channel at 500 messages a second (random bytes, another type's messages,
# truncated ones, impossible array lengths, NaN and absurd values) during a lockstep scenario: no
# process crashes (the run completes), each counts its rejects in PROCESS_STATUS, and the robot
# keeps behaving (zero collisions, and it keeps moving).
#   bad_input_test.sh BUILD_DIR WORLD PROFILE MIN_DISTANCE
set -euo pipefail
build=$1 world=$2 profile=$3 min_distance=$4
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
POLEGUARD_BUILD_DIR=$build "$root/scripts/run_scenario.sh" --world "$world" --profile "$profile" --duration-s 30 \
  --bad-input 500 --out "$out/run" --require-no-collisions --min-distance-m "$min_distance" --min-moving-share 0.6 ||
  { tail -n 5 "$out"/run/*.log; echo "FAILED: the run under bad input"; exit 1; }
cat "$out/run/bad_input.log"
"$build/tests/poleguard_check_status" "$out/run/run.lcmlog" detector controller simulator ||
  { echo "FAILED: a process did not count the bad messages it rejected"; exit 1; }
echo "bad input: the run completed with no collision, every process counted its rejects"

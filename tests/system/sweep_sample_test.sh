#!/usr/bin/env bash
# The CI sample of the sweep: one family, one profile, a fixed list of seeds (from 0-99, the seeds
# the controller may be tuned on; the README's table is on 1000-1099), 30 s runs: no collision in
# any of them.
#   sweep_sample_test.sh BUILD_DIR FAMILY PROFILE SEEDS
set -euo pipefail
build=$1 family=$2 profile=$3 seeds=$4
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
POLEGUARD_BUILD_DIR=$build "$root/scripts/run_sweep.sh" --family "$family" --profile "$profile" --seeds "$seeds" \
  --duration-s 30 --jobs 1 --out "$out/sweep" || { cat "$out"/sweep/runs/*/*/*/*/run.log 2>/dev/null | tail -20; exit 1; }
collided=$(awk -F, 'NR > 1 && $6 > 0 { print $3 " " $4 ": " $6 " collisions, the first at " $14 " s with " $15 }' "$out/sweep/summary.csv")
if [ -n "$collided" ]; then
  echo "FAILED: $collided"
  exit 1
fi
echo "sample $family $profile, seeds $seeds: no collision"

#!/usr/bin/env bash
# One run of a sweep (scripts/run_sweep.sh starts these through GNU parallel): the scenario in
# OUT/runs/CONTROLLER/FAMILY/PROFILE/seedSEED, its figures as row.csv there. A run with a collision
# is run again (lockstep runs repeat exactly) with depth snapshots over the 2 s before its first
# collision, for the report's strip. Skipped when row.csv is there; a run cut short leaves only a
# .partial folder of its own, which the next attempt replaces.
#   scripts/sweep_run.sh OUT DURATION_S CONTROLLER FAMILY PROFILE SEED
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$1 duration=$2 controller=$3 family=$4 profile=$5 seed=$6
dir=$out/runs/$controller/$family/$profile/seed$seed
if [ -f "$dir/row.csv" ]; then
  echo "$controller $family:$seed $profile: done before"
  exit 0
fi
partial=$dir.partial
rm -rf "$partial"
mkdir -p "$partial"
world="$family:$seed"
# Each run on a private bus of its own, even when the sweep was started from inside one.
unset POLEGUARD_PRIVATE_BUS LCM_DEFAULT_URL POLEGUARD_KEY_FILE
if ! "$root/scripts/run_scenario.sh" --world "$world" --seed "$seed" --profile "$profile" --duration-s "$duration" \
  --controller "$controller" --out "$partial/run" --no-snapshots --row-csv "$partial/row.csv" \
  --row-prefix "$controller,$family,${family}_$seed,$profile,$seed" > "$partial/run.log" 2>&1; then
  echo "sweep: $world $profile $controller failed; see $partial/run.log" >&2
  exit 1
fi
collided_at=$(awk -F, '{ print $14 }' "$partial/row.csv")
if [ -n "$collided_at" ]; then
  from=$(awk -v t="$collided_at" 'BEGIN { f = t - 2; print (f < 0 ? 0 : f) }')
  "$root/scripts/run_scenario.sh" --world "$world" --seed "$seed" --profile "$profile" --duration-s "$duration" \
    --controller "$controller" --out "$partial/last_2s" --snapshot-window "$from" "$collided_at" > "$partial/last_2s.log" 2>&1 ||
    { echo "sweep: the rerun of $world $profile $controller failed; see $partial/last_2s.log" >&2; exit 1; }
fi
# Kept: the figures, the pictures, the logs of a run that collided (its rerun's log is the same run).
# Dropped: a collision-free run's log, and the rerun's, which are large and summarised already.
[ -n "$collided_at" ] || rm -f "$partial/run/run.lcmlog"
rm -rf "$partial/last_2s/run.lcmlog" "$partial/last_2s/snapshots"  # the strip holds them
# A run counts as done only once it is whole.
rm -rf "$dir"
mv "$partial" "$dir"
echo "$controller $family:$seed $profile: $(awk -F, '{ printf "%d collisions, %.1f m, moving %.0f %%", $6, $7, $8 }' "$dir/row.csv")"

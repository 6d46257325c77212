#!/usr/bin/env bash
# The scenario sweep: every (controller, family, profile, seed) as a lockstep run of the whole stack,
# each on its own private bus, in parallel through GNU parallel; then DIR/summary.csv (one row a run)
# and DIR/report.md (per family and profile: runs, collision-free share, mean speed, time moving;
# every collision with its top-down picture and the depth and grid of its last 2 s).
#   scripts/run_sweep.sh --family corridor,office --seeds 1000-1099 (or 3,7,12) --profile normal,high_speed
#       [--controller shipped,paper] [--duration-s 60] [--jobs N] [--sshloginfile FILE] --out DIR
# Resumable: a rerun skips every run that finished (its row.csv is there) and redoes the rest. It
# writes only into DIR, and only into a DIR that is empty, new, or a sweep's (.poleguard_sweep).
# --sshloginfile spreads the runs over hosts (GNU parallel's format; ':' is this host): each must
# have this checkout, built, at the same path, and DIR on a file system they share.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${POLEGUARD_BUILD_DIR:-$root/build}
families=random seeds=1000-1004 profiles=normal controllers=shipped duration=60 jobs="" out="" sshloginfile=""
usage() { sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --family) families=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --profile) profiles=$2; shift 2 ;;
    --controller) controllers=$2; shift 2 ;;
    --duration-s) duration=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --sshloginfile) sshloginfile=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) usage ;;
    *) echo "run_sweep.sh: unknown argument $1" >&2; usage ;;
  esac
done
[ -n "$out" ] || { echo "run_sweep.sh: --out DIR is required" >&2; exit 2; }
if [[ "$seeds" =~ ^[0-9]+-[0-9]+$ ]]; then
  [ "${seeds%-*}" -le "${seeds#*-}" ] || { echo "run_sweep.sh: --seeds $seeds is empty" >&2; exit 2; }
  seed_list=$(seq -s " " "${seeds%-*}" "${seeds#*-}")
elif [[ "$seeds" =~ ^[0-9]+(,[0-9]+)*$ ]]; then
  seed_list=${seeds//,/ }
else
  echo "run_sweep.sh: --seeds wants A-B or a list A,B,C, not '$seeds'" >&2
  exit 2
fi
first=${seed_list%% *}
# Each run's stack takes about two cores' worth in bursts: one run a core keeps them busy.
[ -n "$jobs" ] || jobs=$(nproc)
# With POLEGUARD_BUILD_DIR given, that tree is used as it is built (the tests do so).
[ -n "${POLEGUARD_BUILD_DIR:-}" ] || "$root/scripts/build.sh" > /dev/null
IFS=, read -ra family_list <<< "$families"
IFS=, read -ra profile_list <<< "$profiles"
IFS=, read -ra controller_list <<< "$controllers"
check_png=$(mktemp --suffix=.png)
for family in "${family_list[@]}"; do
  "$build/tools/poleguard_draw_world" --world "$family:$first" --output "$check_png" > /dev/null 2>&1 ||
    { rm -f "$check_png"; echo "run_sweep.sh: no world family '$family'" >&2; exit 2; }
done
rm -f "$check_png"
if [ -e "$out" ] && [ ! -e "$out/.poleguard_sweep" ] && [ -n "$(ls -A "$out")" ]; then
  echo "run_sweep.sh: $out holds other things; give a new or empty folder, or a sweep's" >&2
  exit 2
fi
mkdir -p "$out"
out=$(cd "$out" && pwd)
touch "$out/.poleguard_sweep"

jobfile=$(mktemp)
trap 'rm -f "$jobfile"' EXIT
total=0 done_already=0
for controller in "${controller_list[@]}"; do
  for family in "${family_list[@]}"; do
    for profile in "${profile_list[@]}"; do
      for seed in $seed_list; do
        echo "$controller $family $profile $seed" >> "$jobfile"
        total=$((total + 1))
        [ -f "$out/runs/$controller/$family/$profile/seed$seed/row.csv" ] && done_already=$((done_already + 1))
      done
    done
  done
done
echo "sweep: $total runs ($done_already done already), $jobs at a time, ${duration} s each, into $out"
remote=()
[ -z "$sshloginfile" ] || remote=(--sshloginfile "$sshloginfile")
# Progress: each run prints a line as it ends, numbered here as it comes (mawk would hold it in its
# input buffer); on a terminal, parallel's bar too.
bar=()
[ -t 2 ] && bar=(--bar)
status=0
parallel --will-cite --line-buffer --colsep ' ' --jobs "$jobs" "${remote[@]}" "${bar[@]}" --joblog "$out/joblog.txt" \
  "$root/scripts/sweep_run.sh" "$out" "$duration" {1} {2} {3} {4} < "$jobfile" |
  { n=0; while IFS= read -r line; do n=$((n + 1)); echo "sweep [$n/$total] $line"; done; } || status=$?

# The table, from every finished run of this sweep's choice, in a fixed order.
{
  echo "controller,family,world,profile,seed,collisions,distance_m,moving_pct,mean_speed_mps,stops,min_clearance_m,passes_under,stuck_s,first_collision_s,first_hit,falls,ramps_descended,thresholds_crossed"
  while read -r controller family profile seed; do
    row=$out/runs/$controller/$family/$profile/seed$seed/row.csv
    [ -f "$row" ] && cat "$row"
  done < "$jobfile"
} > "$out/summary.csv"
"$build/tools/poleguard_sweep_report" --sweep "$out"
finished=$(($(wc -l < "$out/summary.csv") - 1))
echo "sweep: $finished of $total runs finished; $out/summary.csv, $out/report.md"
[ "$status" -eq 0 ] && [ "$finished" -eq "$total" ] || { echo "sweep: some runs failed (see $out/joblog.txt); rerun to retry them"; exit 1; }

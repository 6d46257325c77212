#!/usr/bin/env bash
# The sweep (scripts/run_sweep.sh) on short runs: a sweep cut short and run again skips what was
# done and gives the same summary.csv as one run straight through; the runs go through GNU parallel
# with a login file naming only this host; the report lists every collision with its pictures.
#   sweep_test.sh BUILD_DIR
set -euo pipefail
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() {
  echo "FAILED: $*"
  exit 1
}
root=$(cd "$(dirname "$0")/../.." && pwd)
export POLEGUARD_BUILD_DIR=$build
# The paper's law hits a box in random:1000 within 8 s: the report has a collision to list.
args=(--family corridor,random --seeds 1000-1001 --profile high_speed --controller shipped,paper --duration-s 8 --jobs 2)

"$root/scripts/run_sweep.sh" "${args[@]}" --out "$work/straight" > "$work/straight.log" 2>&1 ||
  { cat "$work/straight.log"; fail "the straight sweep failed"; }
cat "$work/straight.log"

# Cut short once two runs are done, then run again.
echo ":" > "$work/logins"  # GNU parallel's name for this host
"$root/scripts/run_sweep.sh" "${args[@]}" --sshloginfile "$work/logins" --out "$work/resumed" > "$work/first.log" 2>&1 &
sweep_pid=$!
# A run is done once its folder holds row.csv; a .partial folder (a run still going, or a collided
# run's rerun for its pictures) holds one before that, and is not counted.
runs_done() { find "$work/resumed/runs" -name '*.partial' -prune -o -name row.csv -print 2>/dev/null | wc -l; }
# Each run's progress line shows as it ends, not when the sweep does: the cut waits for one.
for _ in $(seq 600); do
  [ "$(runs_done)" -ge 2 ] && grep -q '^sweep \[' "$work/first.log" && break
  sleep 0.1
done
kill -TERM "$sweep_pid" 2>/dev/null || true
pkill -TERM -f "sweep_run.sh $work/resumed" 2>/dev/null || true
wait "$sweep_pid" 2>/dev/null || true
done_first=$(runs_done)
echo "cut short with $done_first runs done"
[ "$done_first" -ge 2 ] && [ "$done_first" -lt 8 ] || fail "the cut did not fall between runs ($done_first done)"
"$root/scripts/run_sweep.sh" "${args[@]}" --sshloginfile "$work/logins" --out "$work/resumed" > "$work/second.log" 2>&1 ||
  { cat "$work/second.log"; fail "the resumed sweep failed"; }
cat "$work/second.log"
skipped=$(grep -c "done before" "$work/second.log" || true)
[ "$skipped" -eq "$done_first" ] || fail "the rerun skipped $skipped runs, not the $done_first done"
diff "$work/straight/summary.csv" "$work/resumed/summary.csv" || fail "the resumed sweep's summary differs"
[ "$(wc -l < "$work/straight/summary.csv")" -eq 9 ] || fail "summary.csv does not hold 8 runs"

# The report: every collision with its top-down picture, and its last 2 s where it has them.
collisions=$(awk -F, 'NR > 1 && $6 > 0' "$work/straight/summary.csv" | wc -l)
listed=$(grep -c "^### " "$work/straight/report.md" || true)
[ "$collisions" -ge 1 ] || fail "no run collided, so the report's listing of collisions went unchecked"
[ "$listed" -eq "$collisions" ] || fail "report.md lists $listed collisions, summary.csv has $collisions runs with one"
# Each with where it was, from the simulator's log: what was met, its place from the robot, the motion.
placed=$(grep -c "^Where: .* m ahead, .* m left; the robot at .* m/s, .* rad/s$" "$work/straight/report.md" || true)
[ "$placed" -eq "$collisions" ] || fail "report.md places $placed of its $collisions collisions"
grep -o 'runs/[^)]*\.png' "$work/straight/report.md" | while read -r picture; do
  [ -s "$work/straight/$picture" ] || fail "report.md shows $picture, which is not there"
done
# Nothing outside its folder is touched: a folder holding other things is refused.
mkdir "$work/other" && touch "$work/other/keep.txt"
if "$root/scripts/run_sweep.sh" "${args[@]}" --out "$work/other" > "$work/other.log" 2>&1; then fail "it swept into a folder of other things"; fi
grep -q "holds other things" "$work/other.log" || fail "no reason given for refusing the folder"
[ "$(ls "$work/other")" = keep.txt ] || fail "it wrote into the refused folder"
echo "sweep: resumed after $done_first of 8 runs, the same summary.csv; $collisions runs with a collision in the report"

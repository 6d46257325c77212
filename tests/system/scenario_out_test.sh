#!/usr/bin/env bash
# run_scenario.sh's --out (issue 18): a folder holding a user's file is refused (exit 2), the file
# kept; a scenario run's folder is emptied and run again; --help is help, not an error.
#   scenario_out_test.sh BUILD_DIR
# run_scenario.sh makes its own private bus; this script sends nothing itself.
set -euo pipefail
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() {
  echo "FAILED: $*"
  exit 1
}
root=$(cd "$(dirname "$0")/../.." && pwd)
run() { POLEGUARD_BUILD_DIR=$build "$root/scripts/run_scenario.sh" --world "$root/worlds/guard_clear.yaml" --duration-s 2 --no-snapshots "$@"; }
"$root/scripts/run_scenario.sh" --help > "$work/help.txt" || fail "--help exited $?"
grep -q -- "--world" "$work/help.txt" || fail "--help did not say how to run it"
mkdir -p "$work/mine"
echo "a user's notes" > "$work/mine/notes.txt"
status=0
run --out "$work/mine" > "$work/refused.log" 2>&1 || status=$?
[ "$status" -eq 2 ] || { cat "$work/refused.log"; fail "a folder with a user's file was not refused (exit $status)"; }
grep -q "holds files that are not a scenario run" "$work/refused.log" || { cat "$work/refused.log"; fail "the refusal did not say why"; }
[ "$(cat "$work/mine/notes.txt")" = "a user's notes" ] || fail "the user's file was touched"
run --out "$work/run" > /dev/null 2>&1 || fail "a new folder's run failed"
echo "left over" > "$work/run/old.txt"
run --out "$work/run" > /dev/null 2>&1 || fail "a scenario run's folder was not run again"
[ ! -e "$work/run/old.txt" ] || fail "a scenario run's folder was not emptied"
[ -e "$work/run/summary.txt" ] || fail "the second run left no summary"
# A picture of the run's timeline.csv (scripts/plot_timeline.sh, gnuplot): a PNG; a CSV that is not
# a timeline is refused, naming the missing column.
"$root/scripts/plot_timeline.sh" "$work/run/timeline.csv" "$work/timeline.png" > /dev/null 2> "$work/plot.log" ||
  { cat "$work/plot.log"; fail "plot_timeline.sh failed"; }
[ "$(head -c 8 "$work/timeline.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] && [ "$(stat -c %s "$work/timeline.png")" -gt 20000 ] ||
  fail "plot_timeline.sh did not draw a PNG"
echo "a,b" > "$work/other.csv"
status=0
"$root/scripts/plot_timeline.sh" "$work/other.csv" 2> "$work/plot.log" || status=$?
[ "$status" -eq 2 ] && grep -q "has no column t_s" "$work/plot.log" || fail "a CSV that is not a timeline was not refused"
echo "scenario --out: a user's folder refused and kept, a run's folder run again, --help helps; the timeline drawn"

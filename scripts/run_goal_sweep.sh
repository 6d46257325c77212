#!/usr/bin/env bash
# Goal mode across the sweep's families (issue 17): for each (family, seed, profile) a goal the
# robot can reach (poleguard_pick_goal: a way of 3 to 6 m from the start), then a lockstep run of the
# whole stack with the controller in goal mode, each on its own private bus, in parallel through
# GNU parallel. DIR/goals.csv: one row a run (family, seed, profile, the lattice way's length,
# collisions, the goal's state, when, and why).
#   scripts/run_goal_sweep.sh --family clutter,office --seeds 2000-2009 --profile normal [--duration-s 60]
#       [--jobs N] --out DIR
# A run passes when it touched nothing and the goal was reached, or said blocked with a reason; the
# script exits 1 unless every run passed (a world with no such place for a goal is not run).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${POLEGUARD_BUILD_DIR:-$root/build}
families=clutter seeds=2000-2004 profiles=normal duration=60 jobs=2 out=""
usage() { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --family) families=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --profile) profiles=$2; shift 2 ;;
    --duration-s) duration=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) usage ;;
    *) echo "run_goal_sweep.sh: unknown argument $1" >&2; usage ;;
  esac
done
[ -n "$out" ] || { echo "run_goal_sweep.sh: --out DIR is required" >&2; exit 2; }
[[ "$seeds" =~ ^[0-9]+-[0-9]+$ ]] || { echo "run_goal_sweep.sh: --seeds wants A-B, not '$seeds'" >&2; exit 2; }
mkdir -p "$out"
one() {  # FAMILY SEED PROFILE
  local family=$1 seed=$2 profile=$3 dir="$out/$1_$2_$3"
  mkdir -p "$dir"
  if ! "$build/tools/poleguard_pick_goal" --world "$family:$seed" > "$dir/goal.yaml" 2> "$dir/pick.log"; then
    echo "$family,$seed,$profile,,,no goal," > "$dir/row.csv"
    return
  fi
  local way
  way=$(sed -n 's/.*its way on the lattice \([0-9.]*\) m.*/\1/p' "$dir/goal.yaml")
  "$root/scripts/run_scenario.sh" --world "$family:$seed" --seed "$seed" --profile "$profile" --duration-s "$duration" \
    --operator-script "$dir/goal.yaml" --out "$dir/run" --no-snapshots > "$dir/run.log" 2>&1 || true
  local summary="$dir/run/summary.txt" collisions state when why
  collisions=$(sed -n 's/^  collisions *//p' "$summary" 2>/dev/null || echo "?")
  state=$(sed -n 's/^  goal *\([a-z]*\) after.*/\1/p' "$summary" 2>/dev/null)
  when=$(sed -n 's/^  goal *[a-z]* after \([0-9.]*\) s.*/\1/p' "$summary" 2>/dev/null)
  why=$(sed -n 's/^  goal *[a-z]* after [0-9.]* s, [0-9.]* m from it: //p' "$summary" 2>/dev/null | tr -d ',"' | cut -c1-160)
  echo "$family,$seed,$profile,$way,$collisions,${state:-none},${when:-},\"$why\"" > "$dir/row.csv"
}
export -f one
export out build root duration
IFS=, read -ra fams <<< "$families"
IFS=, read -ra profs <<< "$profiles"
for f in "${fams[@]}"; do for s in $(seq "${seeds%-*}" "${seeds#*-}"); do for p in "${profs[@]}"; do echo "$f $s $p"; done; done; done |
  parallel -j "$jobs" --colsep ' ' one {1} {2} {3}
echo "family,seed,profile,way_m,collisions,goal,after_s,why" > "$out/goals.csv"
cat "$out"/*/row.csv | sort >> "$out/goals.csv"
# Exits 1 when a run touched something, or ended with its goal neither reached nor said blocked.
# A world with no place for a goal (a dense room) is counted apart, not run.
awk -F, 'NR > 1 && $6 == "no goal" { none++; next }
  NR > 1 { n++; c += ($5 + 0 > 0 || $5 == "?"); r += ($6 == "reached"); b += ($6 == "blocked") }
  END { printf "goal sweep: %d runs, %d with contact, %d reached, %d blocked (said why), %d neither; %d worlds without a goal\n",
               n, c, r, b, n - r - b, none;
        exit (c > 0 || n - r - b > 0) ? 1 : 0 }' "$out/goals.csv"

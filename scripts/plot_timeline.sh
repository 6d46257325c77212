#!/usr/bin/env bash
# A picture of a run's timeline.csv (poleguard_scenario_report's, in every run_scenario.sh --out
# folder): speed measured and commanded, turn rate, clearance to the nearest obstacle, the command's
# reason and the collisions, over time. With gnuplot (Debian's gnuplot-nox).
#   scripts/plot_timeline.sh TIMELINE.csv [OUT.png]       (default: timeline.png beside the CSV)
set -euo pipefail
if [ $# -lt 1 ] || [ "$1" = --help ] || [ "$1" = -h ]; then
  sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'
  [ $# -ge 1 ] && exit 0 || exit 2
fi
csv=$1
out=${2:-$(dirname "$csv")/timeline.png}
[ -f "$csv" ] || { echo "plot_timeline.sh: $csv: no such file" >&2; exit 2; }
header=$(head -n 1 "$csv")
for column in t_s linear_mps angular_radps clearance_m collisions command_reason command_linear_mps; do
  case ",$header," in *",$column,"*) ;; *) echo "plot_timeline.sh: $csv has no column $column: not a timeline.csv" >&2; exit 2 ;; esac
done
command -v gnuplot > /dev/null || { echo "plot_timeline.sh: gnuplot is missing (apt-get install gnuplot-nox)" >&2; exit 2; }
gnuplot <<GNUPLOT
set datafile separator ","
set terminal pngcairo size 1200,1000 font ",10" noenhanced
set output "$out"
set key autotitle columnhead outside right
set multiplot layout 4,1 title "$(basename "$(dirname "$(realpath "$csv")")"): timeline"
set grid
set offsets 0, 0, graph 0.05, graph 0.05
set ylabel "m/s"
plot "$csv" using "t_s":"linear_mps" with lines title "speed", "" using "t_s":"command_linear_mps" with lines title "commanded"
set ylabel "rad/s"
plot "$csv" using "t_s":"angular_radps" with lines title "turn rate", "" using "t_s":"command_angular_radps" with lines title "commanded"
set ylabel "m"
plot "$csv" using "t_s":"clearance_m" with lines title "clearance", "" using "t_s":"collisions" with steps title "collisions"
set ylabel "reason"
set xlabel "simulated time, s"
set yrange [-0.5:10.5]
set offsets 0, 0, 0, 0
set ytics ("cruise" 0, "avoid" 1, "blind stop" 2, "blind turn" 3, "stale" 4, "stop" 5, "recover" 6, "requested" 7, "guard slow" 8, "around" 9, "guard stop" 10)
plot "$csv" using "t_s":"command_reason" with steps title "command"
unset multiplot
GNUPLOT
echo "$out"

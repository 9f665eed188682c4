#!/usr/bin/env bash
# Where an AntPush policy uses each option (not CI): a top-down PNG of the
# torso's path in its deterministic episodes, coloured by the policy's
# option, beside the shipped demos coloured by the composed expert's stage
# (0 walk to the block, 1 push it, 2 into the corridor, 3 up to the goal).
#
#   bash bench/antpush_options.sh POLICY.pt OUT.png [EPISODES]
set -euo pipefail
source "$(dirname "$0")/../scripts/env.sh"
[ $# -ge 2 ] || { echo "usage: bash bench/antpush_options.sh POLICY.pt OUT.png [EPISODES]" >&2; exit 2; }
policy=$1 png=$2 episodes=${3:-20}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$ws/devel/bin/hairl_evaluate" "$policy" --episodes "$episodes" --bag "$tmp/policy.bag" > "$tmp/evaluation.txt"
# The observation starts with the torso's qpos: x, y (columns 5 and 6).
"$ws/devel/bin/hairl_demos" info "$tmp/policy.bag" --task antpush --csv "$tmp/policy.csv" > /dev/null
"$ws/devel/bin/hairl_demos" info "$repo/data/demos/antpush.bag" --task antpush --csv "$tmp/demos.csv" > /dev/null
summary=$(sed -n 's/.*episodes of [^:]*: //p' "$tmp/evaluation.txt")
gnuplot <<GNUPLOT
set terminal pngcairo size 1200,620
set output "$png"
set datafile separator ","
set multiplot layout 1,2 title "AntPush, top down: $(basename "$policy") ($summary)" noenhanced
set size ratio -1
set xrange [-12:12]; set yrange [-4:20]
set xlabel "x (m)"; set ylabel "y (m)"
set key outside bottom horizontal
# The Push maze's free cells (8 m; the ant starts in the one at the origin),
# the movable block's start (0, 8) and the goal (0, 19).
cells_x = "0 -8 -8 0 8 0"; cells_y = "0 0 8 8 8 16"
do for [k=1:6] {
  cx = word(cells_x, k) + 0; cy = word(cells_y, k) + 0
  set object 10+k rect from cx-4,cy-4 to cx+4,cy+4 fc rgb "gray88" fs solid noborder back }
set object 2 rect from -2,6 to 2,10 fs empty border lc rgb "gray40" dt 2 back
set object 1 circle at 0,19 size 0.6 fc rgb "gold" fs solid front
palette = "#1f77b4 #ff7f0e #2ca02c #d62728 #9467bd #8c564b #e377c2 #7f7f7f"
set title "demos: the expert's stages"
plot for [o=0:3] "$tmp/demos.csv" every 3::1 using (column(3)==o ? column(5) : 1/0):6 \
  with points pt 7 ps 0.3 lc rgb word(palette, o+1) title sprintf("stage %d", o)
set title "policy: its options"
plot for [o=0:3] "$tmp/policy.csv" every 3::1 using (column(3)==o ? column(5) : 1/0):6 \
  with points pt 7 ps 0.3 lc rgb word(palette, o+1) title sprintf("option %d", o)
unset multiplot
GNUPLOT
echo "wrote $png"

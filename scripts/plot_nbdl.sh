#!/usr/bin/env bash
# Runs scenarios/nbdl-15g-frontal.yaml and draws the model against the NBDL volunteers' mean +- 1 SD
# (docs/figures/nbdl-head-pitch.svg, docs/figures/nbdl-head-accel-x.svg), then prints the ISO/TS
# 18571 ratings of both head channels (the table in docs/validation.md). Needs gnuplot (Debian
# package gnuplot-nox; used only here, not at build or test time).
# Usage: scripts/plot_nbdl.sh [BUILD_DIR]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
occusim="${1:-build}/occusim"
data=validation/data/nbdl-15g/nbdl15g_t1_and_head.csv
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$occusim" run -q scenarios/nbdl-15g-frontal.yaml -o "$out"
csv="$out/channels.csv"

# The model's columns by header name (gnuplot reads them by number).
col() { head -1 "$csv" | tr ',' '\n' | grep -nxF "$1" | cut -d: -f1; }
c_pitch=$(col "head.lab.flexion [deg]")
c_acc=$(col "head.cg.lab.acc.x [m/s^2]")

plot() {  # $1 file, $2 title, $3 y label, $4 data mean column, $5 data sd column, $6 model expression, $7 key
  gnuplot <<GP
set terminal svg size 720,420 dynamic font "sans,12"
set output "$1"
set datafile separator ","
set title "$2"
set xlabel "time [ms]"
set ylabel "$3"
set grid
set key $7
plot "$data" skip 1 using 1:(\$$4-\$$5):(\$$4+\$$5) with filledcurves lc rgb "#c6dbef" title "volunteers mean ± 1 SD (NBDL, n = 7)", \
     "$data" skip 1 using 1:$4 with lines lw 2 lc rgb "#08519c" title "volunteers mean", \
     "$csv" skip 1 using (\$1*1000):($6) with lines lw 2 lc rgb "#d94801" title "occusim head-neck model"
GP
}
plot docs/figures/nbdl-head-pitch.svg "NBDL 15 g frontal: head pitch (flexion positive)" "head pitch [deg]" 14 15 "\$$c_pitch" "top right"
plot docs/figures/nbdl-head-accel-x.svg "NBDL 15 g frontal: head x acceleration (laboratory)" "head x acceleration [g]" 12 13 "\$$c_acc/9.80665" "bottom right"

for pair in "head.lab.flexion Head_YrotDisp_avg deg" "head.cg.lab.acc.x Head_XAccel_avg g"; do
  set -- $pair
  "$occusim" compare "$csv:$1" "$data:$2" --test-time t_ms --test-time-unit ms --test-unit "$3"
done

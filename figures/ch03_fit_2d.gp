# Chapter 03, the 2-d fit: the target sin(pi x) cos(pi y) and the trained network on a 41 x 41 grid.
# Data: <data>/ch03_nn/fit_2d.csv from ch03_neural_networks (see scripts/figures.sh).
load "figures/style.gp"
set terminal pngcairo size 1200,520 enhanced font "DejaVu Sans,11"
set output out."/ch03_fit_2d.png"
set multiplot layout 1,3 title "2-d function: target, network, and their difference"
set view map
set size ratio -1
set xlabel "x"
set ylabel "y"
unset key
set palette defined (-1 "#2166ac", 0 "#f7f7f7", 1 "#b2182b")
f = data."/ch03_nn/fit_2d.csv"
set cbrange [-1:1]
set title "target sin({/Symbol p}x) cos({/Symbol p}y)"
plot f using "x":"y":"target" with image
set title "network"
plot f using "x":"y":"prediction" with image
# The difference's colour scale: symmetric, from the data, rounded up to 0.05, so no point saturates.
stats f using (abs(column("prediction") - column("target"))) nooutput
m = ceil(STATS_max * 20) / 20.0
set title sprintf("network - target (scale {/Symbol \261}%.2f)", m)
set cbrange [-m:m]
plot f using "x":"y":(column("prediction") - column("target")) with image
unset multiplot

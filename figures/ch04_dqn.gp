# Chapter 04, DQN on CartPole-v1: the mean greedy evaluation return of each seed (thin, unsmoothed)
# and their mean over seeds (thick), with uniform and with prioritized replay.
# Data: <data>/ch04/<replay>/seed<k>/evaluations.csv from ch04_dqn (scripts/ch04_results.sh).
load "figures/style.gp"
set terminal pngcairo size 1200,560 enhanced font "DejaVu Sans,11"
set output out."/ch04_dqn.png"
set multiplot layout 1,2 title "DQN on CartPole-v1: mean return of 100 greedy episodes per evaluation, 5 seeds"
set xlabel "environment step"
set ylabel "evaluation return"
set yrange [0:520]
set key below horizontal nobox noopaque maxrows 2
set xtics 20000
do for [kind in "uniform prioritized"] {
  set title kind." replay"
  dir = data."/ch04/".kind
  # All seeds in one stream with a single header, for the mean over seeds.
  all = "< awk 'FNR > 1 || NR == 1' ".dir."/seed*/evaluations.csv"
  plot for [k=1:5] dir."/seed".k."/evaluations.csv" using "step":"return" smooth unique with lines lw 1 \
         lc rgb seedcolor(k) title sprintf("seed %d", k), \
       all using "step":"return" smooth unique with lines lw 3 lc rgb meancolor title "mean over seeds", \
       475 with lines dt 2 lc rgb "#444444" title "solved (475)"
}
unset multiplot

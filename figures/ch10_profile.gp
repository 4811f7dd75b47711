# Chapter 10's performance profiles: for each algorithm, the fraction of its runs (every task and
# seed) whose normalised final score is above tau (0: the random policy, 1: the published TD3 at
# 1M steps). Drawn by `ch10_experiments collect figure3` from results/curves/performance_profile.csv:
#   gnuplot -e "curves='DIR'; png='FILE'" figures/ch10_profile.gp
load "figures/style.gp"
set terminal pngcairo size 700,480 enhanced font "DejaVu Sans,10" linewidth 1.5
set output png
f = curves."/performance_profile.csv"
n = system("head -1 '".f."' | tr ',' '\\n' | wc -l") - 1
set title "Performance profiles: every run of every task (Agarwal et al. 2021)"
set xlabel "normalised final score tau (0: random policy, 1: published TD3 at 1M steps)"
set ylabel "fraction of runs with score > tau"
set yrange [0:1.02]
set key top right noenhanced
plot for [k = 2:n + 1] f using 1:k with steps lw 2 title columnhead(k)

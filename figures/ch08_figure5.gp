# The paper's Figure 5: the stationary distribution of the bounded random walk of Proposition 1
# over the value bins, for several probabilities q of a step up (the swap test improving the
# policy). Lines: the closed form (8.2); points: a simulated walk of 1,000,000 steps.
# Data: <data>/ch08/stationary.csv from ch08_random_walk (the defaults; scripts/figures.sh --only ch08).
load "figures/style.gp"
set output out."/ch08_figure5.png"
rows(q) = "< awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == \"q\") c = i; print; next } $c == ".q."' ".data."/ch08/stationary.csv"
set title "Bounded random walk: stationary distribution over the value bins (21 bins)"
set xlabel "value bin k (v = v_{min} + k {/Symbol D})"
set ylabel "stationary probability"
set key top left
set xrange [-0.5:20.5]
set yrange [0:1]
plot for [q in "0.5 0.6 0.7 0.8 0.9"] rows(q) using "bin":"closed_form" with lines lw 2 title "q = ".q, \
     for [q in "0.5 0.6 0.7 0.8 0.9"] rows(q) using "bin":"simulation" with points pt 7 ps 0.6 lc rgb "#444444" \
       title (q eq "0.5" ? "simulated" : "")

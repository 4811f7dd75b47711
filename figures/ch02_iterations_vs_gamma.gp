# Chapter 02, iterations to convergence as gamma grows: Value Iteration (backups until
# ||v_k - v_{k-1}|| <= epsilon), Policy Iteration (policy evaluations), and the sweeps that
# iterative policy evaluation spends inside Policy Iteration.
# Data: <data>/ch02_pi/gamma_sweep.csv from ch02_policy_iteration (see scripts/figures.sh).
load "figures/style.gp"
set output out."/ch02_iterations_vs_gamma.png"
set title "Iterations to convergence on FrozenLake 8x8 (slippery)"
set logscale xy
set xlabel "effective horizon 1 / (1 - {/Symbol g})"
set ylabel "count"
set key top left
set yrange [1:3e5]
f = data."/ch02_pi/gamma_sweep.csv"
plot f using (1/(1-column("gamma"))):"vi_iterations" with linespoints pt 7 title "Value Iteration: backups", \
     f using (1/(1-column("gamma"))):"pi_iterations" with linespoints pt 5 title "Policy Iteration (exact evaluation): policy evaluations", \
     f using (1/(1-column("gamma"))):"pi_iterative_iterations" with linespoints pt 4 ps 2 dt 2 title "Policy Iteration (iterative evaluation): policy evaluations (large squares)", \
     f using (1/(1-column("gamma"))):"pi_sweeps" with linespoints pt 9 title "Policy Iteration (iterative evaluation): evaluation sweeps"

# Chapter 01, Value Iteration's convergence: ||v_k - v*||_inf against the rate bound
# gamma^k ||v_0 - v*|| (eq. 1.5) and the paper's form gamma^k r_max / (1 - gamma) (Section 2.1).
# Data: <data>/ch01_vi/vi.csv from ch01_value_iteration (see scripts/figures.sh for the command).
load "figures/style.gp"
set output out."/ch01_vi_error.png"
set title "Value Iteration on FrozenLake 8x8 (slippery), {/Symbol g} = 0.99"
set logscale y
set format y "10^{%L}"
set xlabel "iteration k"
set ylabel "sup-norm distance"
set yrange [1e-12:1e3]
f = data."/ch01_vi/vi.csv"
plot f using "iteration":"error" with lines lw 2 title "||v_k - v*||_{/Symbol \245}", \
     f using "iteration":"bound" with lines dt 2 title "{/Symbol g}^k ||v_0 - v*|| (eq. 1.5)", \
     f using "iteration":"paper_bound" with lines dt 3 title "{/Symbol g}^k r_{max} / (1 - {/Symbol g}) (paper)", \
     f using "iteration":"delta" with lines lt 4 title "||v_k - v_{k-1}|| (the stopping test)"

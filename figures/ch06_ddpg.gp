# Chapter 06: DDPG against TD3 on InvertedPendulum, 5 seeds each: every seed's mean evaluation
# return of the online actor (10 deterministic episodes every 5,000 steps; thin, unsmoothed) and
# the mean over seeds (thick).
# Data: <data>/ch06/ddpg/InvertedPendulum/seed<k>/ and <data>/ch07/td3/InvertedPendulum/seed<k>/
# evaluations.csv, from scripts/ch07_results.sh.
load "figures/style.gp"
set terminal pngcairo size 1200,560 enhanced font "DejaVu Sans,11"
set output out."/ch06_ddpg.png"
online(files) = "< awk -F, 'FNR == 1 { for (i = 1; i <= NF; i++) if ($i == \"actor\") c = i; if (NR == 1) print; next } $c == \"online\"' ".files
set multiplot layout 1,2 title "InvertedPendulum: DDPG (our-ddpg) and TD3 (td3-current), each seed unsmoothed and the mean"
set xlabel "environment step"
set ylabel "evaluation return"
set yrange [0:1100]
set xtics 20000
set key below horizontal nobox noopaque maxrows 2
do for [algo in "ddpg td3"] {
  dir = data.(algo eq "ddpg" ? "/ch06/ddpg" : "/ch07/td3")."/InvertedPendulum"
  seeds = system("ls -d ".dir."/seed* 2>/dev/null | wc -l") + 0
  set title (algo eq "ddpg" ? "DDPG" : "TD3").sprintf(", %d seeds", seeds)
  plot for [k=1:seeds] online(dir."/seed".k."/evaluations.csv") using "step":"return" smooth unique with lines lw 1 \
         lc rgb seedcolor(k) title sprintf("seed %d", k), \
       online(dir."/seed*/evaluations.csv") using "step":"return" smooth unique with lines lw 3 lc rgb meancolor \
         title "mean over seeds", \
       1000 with lines dt 2 lc rgb "#444444" title "the maximum (1000)"
}
unset multiplot

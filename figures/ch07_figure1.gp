# The paper's Figure 1: TD3's individual, unsmoothed learning curves (thin; mean return of 10
# deterministic evaluation episodes of the online actor, every 5,000 steps) and their mean over
# seeds (thick), on Hopper and InvertedPendulum. The published TD3 curves (sfujim/TD3,
# docs/reference/algorithms.md 2.3) give about 2400 on Hopper at 300,000 steps (seeds 900-3550).
# Data: <data>/ch07/td3/<Task>/seed<k>/evaluations.csv from ch07_td3 (scripts/ch07_results.sh).
load "figures/style.gp"
set terminal pngcairo size 1200,560 enhanced font "DejaVu Sans,11"
set output out."/ch07_figure1.png"
# The online actor's rows of every seed's evaluations.csv, header once (columns found by name).
online(files) = "< awk -F, 'FNR == 1 { for (i = 1; i <= NF; i++) if ($i == \"actor\") c = i; if (NR == 1) print; next } $c == \"online\"' ".files
$published << EOD
step,mean,low,high
300000,2400,900,3550
EOD
set multiplot layout 1,2 title "TD3 (td3-current): each seed unsmoothed, and the mean over seeds"
set xlabel "environment step"
set ylabel "evaluation return"
set key below horizontal nobox noopaque maxrows 2
do for [task in "Hopper InvertedPendulum"] {
  dir = data."/ch07/td3/".task
  seeds = system("ls -d ".dir."/seed* 2>/dev/null | wc -l") + 0
  set title task.sprintf(" (%d seeds)", seeds)
  if (task eq "Hopper") { set yrange [0:4000]; set xrange [0:315000]; set xtics 50000 } else { set yrange [0:1100]; set xrange [*:*]; set xtics 20000 }
  if (task eq "Hopper") {
    plot for [k=1:seeds] online(dir."/seed".k."/evaluations.csv") using "step":"return" smooth unique with lines lw 1 \
           lc rgb seedcolor(k) title sprintf("seed %d", k), \
         online(dir."/seed*/evaluations.csv") using "step":"return" smooth unique with lines lw 3 lc rgb meancolor \
           title "mean over seeds", \
         $published using "step":"mean":"low":"high" with yerrorbars pt 7 lc rgb "#d62728" \
           title "published TD3 at 300k: mean, seed range"
  } else {
    plot for [k=1:seeds] online(dir."/seed".k."/evaluations.csv") using "step":"return" smooth unique with lines lw 1 \
           lc rgb seedcolor(k) title sprintf("seed %d", k), \
         online(dir."/seed*/evaluations.csv") using "step":"return" smooth unique with lines lw 3 lc rgb meancolor \
           title "mean over seeds", \
         1000 with lines dt 2 lc rgb "#444444" title "the maximum (1000)"
  }
}
unset multiplot

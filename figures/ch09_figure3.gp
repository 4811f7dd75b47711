# A panel of the paper's Figure 3 on InvertedPendulum: TD3 against Conservative TD3, the online
# and the target actor of each, every seed unsmoothed (thin; mean return of 10 deterministic
# episodes every 1,000 steps) and the mean over seeds (thick). No seed is left out.
# Data: <data>/ch09/{td3,ctd3}/InvertedPendulum/seed<k>/evaluations.csv (scripts/ch09_results.sh).
# algos="ctd3 ctd3-no-escape" compares C-TD3 with and without its escape (VARIANTS=ctd3-no-escape bash scripts/ch09_results.sh).
load "figures/style.gp"
if (!exists("name")) name = "ch09_figure3"
if (!exists("algos")) algos = "td3 ctd3"
label(a) = a eq "td3" ? "TD3" : a eq "ctd3" ? "C-TD3" : a eq "ctd3-no-escape" ? "C-TD3 without the escape" : a
set terminal pngcairo size 1200,1000 enhanced font "DejaVu Sans,11"
set output out."/".name.".png"
rows(files, actor) = "< awk -F, 'FNR == 1 { for (i = 1; i <= NF; i++) if ($i == \"actor\") c = i; if (NR == 1) print; next } $c == \"".actor."\"' ".files
set multiplot layout 2,2 title (algos eq "td3 ctd3" ? "InvertedPendulum: TD3 (td3-2018) and Conservative TD3 (ctd3), each seed unsmoothed and the mean" : "InvertedPendulum: ".label(word(algos, 1))." and ".label(word(algos, 2)).", each seed unsmoothed and the mean")
set xlabel "environment step"
set ylabel "evaluation return"
set yrange [0:1100]
set key below horizontal nobox noopaque maxrows 2
# A seed failed when its online actor's best evaluation never exceeded the random policy's mean plus
# 3 standard deviations, 15.0 on InvertedPendulum (chapter 10's rule (10.9)); it is drawn dashed and
# named, and it stays in the mean.
failure_level = 15.0
do for [algo in algos] {
  do for [actor in "online target"] {
    dir = data."/ch09/".algo."/InvertedPendulum"
    seeds = system("ls -d ".dir."/seed* 2>/dev/null | wc -l") + 0
    set title label(algo).", ".actor." actor".sprintf(" (%d seeds)", seeds)
    ok = ""
    failed = ""
    do for [k=1:seeds] {
      stats rows(dir."/seed".k."/evaluations.csv", "online") using "return" nooutput
      if (STATS_max <= failure_level) { failed = failed." ".k } else { ok = ok." ".k }
    }
    plot for [k in ok] rows(dir."/seed".k."/evaluations.csv", actor) using "step":"return" smooth unique with lines lw 1 \
           lc rgb seedcolor(k + 0) title "seed ".k, \
         for [k in failed] rows(dir."/seed".k."/evaluations.csv", actor) using "step":"return" smooth unique with lines \
           lw 2 dt 2 lc rgb seedcolor(k + 0) title "seed ".k." (failed)", \
         rows(dir."/seed*/evaluations.csv", actor) using "step":"return" smooth unique with lines lw 3 lc rgb meancolor \
           title "mean over seeds", \
         1000 with lines dt 2 lc rgb "#444444" title "the maximum (1000)"
  }
}
unset multiplot

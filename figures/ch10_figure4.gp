# The paper's Figure 4 from chapter 10's figure4 experiment: why Conservative TD3 is sub-optimal on
# Ant. (a), (b): the std of the online and of the target actor's test episodes at each swap test;
# (c): the difference of their means; (d): the target actor's mean return at confidence 0.9 (the
# figure3 runs) and 0.2. Every seed is drawn; drawn by `ch10_experiments collect`:
#   gnuplot -e "curves='DIR'; labels='ctd3-c0.2 figure3_ctd3'; png='FILE'" figures/ch10_figure4.gp
load "figures/style.gp"
set terminal pngcairo size 1100,800 enhanced font "DejaVu Sans,10" linewidth 1.2
set output png
swaps = curves."/swaps_figure3_ctd3_Ant.csv"
have_swaps = system("test -f '".swaps."' && echo 1 || echo 0") + 0
seeds = have_swaps ? system("tail -n +2 '".swaps."' | cut -d, -f2 | sort -un | tr '\\n' ' '") : ""
set multiplot layout 2, 2 title "Conservative TD3 on Ant (the paper's Figure 4)"
set xlabel "environment step"
set key top left font ",8"
panel(col, what) = sprintf("plot for [s in seeds] '< awk -F, -v s='.s.' \"NR == 1 || \\$2 == s\" %s' using 'step':'%s' with lines lw 0.8 title 'seed '.s", swaps, col)
do for [p = 1:3] {
  col = p == 1 ? "std_online" : p == 2 ? "std_target" : "mean_difference"
  set title p == 1 ? "(a) std of the online actor's test returns" : p == 2 ? "(b) std of the target actor's test returns" : "(c) mean online - mean target"
  set ylabel p == 3 ? "return" : "std of the returns"
  if (have_swaps) { eval(panel(col, "")) } else { plot NaN title "no figure3 Ant runs at this scale" }
}
set title "(d) the target actor at confidence 0.9 (figure3) and 0.2"
set ylabel "evaluation return"
set key bottom right
d = ""
do for [l in labels] {
  f = curves."/".l."_Ant.csv"
  if (system("test -f '".f."' && echo 1 || echo 0") + 0) { d = d.(d eq "" ? "" : ", ")."'".f."' using 'step':'mean_target' with lines lw 2.5 title '".l."' noenhanced" }
}
if (d ne "") { eval("plot ".d) } else { plot NaN notitle }
unset multiplot

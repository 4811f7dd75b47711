# Chapter 10's learning curves, one panel per task: every seed unsmoothed (thin) and the mean over
# seeds (thick), for each variant. Drawn by `ch10_experiments collect` from results/curves/:
#   gnuplot -e "curves='DIR'; tasks='Hopper Ant'; labels='td3-2018 ctd3'; actors='reported'; heading='...'; png='FILE'" figures/ch10_curves.gp
# actors: "reported" (Conservative TD3's target actor, any other algorithm's online actor), or a
# list of "online" and "target"; means_only=1 draws the means only (Figure 12).
load "figures/style.gp"
if (!exists("actors")) actors = "reported"
if (!exists("heading")) heading = ""
if (!exists("means_only")) means_only = "0"
n = words(tasks)
cols = n >= 3 ? 3 : n
rows = (n + cols - 1) / cols
set terminal pngcairo size 520 * cols, 400 * rows + 40 enhanced font "DejaVu Sans,10" linewidth 1.2
set output png
is_ctd3(l) = strstrt(l, "ctd3") > 0
actor_of(l, a) = a eq "reported" ? (is_ctd3(l) ? "target" : "online") : a
file(l, t) = curves."/".l."_".t.".csv"
exists_file(f) = system("test -f '".f."' && echo 1 || echo 0") + 0
seeds_in(f) = system("head -1 '".f."' | tr ',' '\\n' | grep -c '^online_seed'") + 0
seed_name(f, k) = system("head -1 '".f."' | tr ',' '\\n' | grep '^online_seed' | sed -n ".k."p | sed 's/online_//'")
# A failed seed (10.9) is drawn dashed: curves/<variant>_<task>_failed.txt names them ("seed3 seed5").
failed_of(l, t) = system("cat '".curves."/".l."_".t."_failed.txt' 2>/dev/null")
is_failed(list, s) = strstrt(" ".list." ", " ".s." ") > 0
set multiplot layout rows, cols title heading
set xlabel "environment step"
set ylabel "evaluation return"
set key bottom right font ",8"
do for [t in tasks] {
  set title t
  # The plot command is built as text, so that absent variants leave no empty plot.
  cmd = ""
  do for [i = 1:words(labels)] {
    l = word(labels, i)
    f = file(l, t)
    if (exists_file(f)) {
      do for [j = 1:words(actors)] {
        a = actor_of(l, word(actors, j))
        lt = (i - 1) * words(actors) + j
        if (means_only eq "0") {
          failed = failed_of(l, t)
          do for [k = 1:seeds_in(f)] {
            s = seed_name(f, k)
            cmd = cmd.(cmd eq "" ? "" : ", ")."'".f."' using 'step':'".a."_".s."' with lines lw 0.6 lt ".lt." dt ".(is_failed(failed, s) ? 2 : 1)." ".(is_failed(failed, s) ? "title '".l." ".s." failed (10.9)' noenhanced" : "notitle")
          }
        }
        cmd = cmd.(cmd eq "" ? "" : ", ")."'".f."' using 'step':'mean_".a."' with lines lw 2.5 lt ".lt." title '".l." (".a.")' noenhanced"
      }
    }
  }
  if (cmd ne "") { eval("plot ".cmd) } else { set label 1 "no runs yet" at graph 0.5, 0.5 center; unset key; plot [0:1] [0:1] -1 notitle; unset label 1; set key bottom right font ",8" }
}
unset multiplot

# Shared look of every figure. Scripts are run from the project root by scripts/figures.sh:
#   gnuplot -e "data='DIR'; out='DIR'" figures/NAME.gp
# `data` holds one folder per run (named after the script's needs), `out` receives the PNG.
if (!exists("data")) data = "figures/data"
if (!exists("out")) out = "figures/png"
set terminal pngcairo size 960,600 enhanced font "DejaVu Sans,11" linewidth 1.5
set datafile separator ","
set datafile columnheaders
set grid lc rgb "#dddddd"
set key top right box opaque
set border lc rgb "#444444"
set linetype 1 lc rgb "#1f77b4"
set linetype 2 lc rgb "#d62728"
set linetype 3 lc rgb "#2ca02c"
set linetype 4 lc rgb "#9467bd"
set linetype 5 lc rgb "#ff7f0e"
# One colour per seed, the same seed the same colour in every figure (Tableau 10); the mean over
# seeds is thick black. Keys go below the plot, where they cover no data.
seedcolor(k) = word("#1f77b4 #ff7f0e #2ca02c #d62728 #9467bd #8c564b #e377c2 #7f7f7f #bcbd22 #17becf", (k - 1) % 10 + 1)
meancolor = "#000000"

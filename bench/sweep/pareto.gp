# The Pareto plot of the speed-accuracy sweep (README "The measured trade").
# From the repository root, after build/bench/sweep/glint_sweep --out docs/sweep:
#   gnuplot bench/sweep/pareto.gp                  # 256x256
#   gnuplot -e "size=128" bench/sweep/pareto.gp    # another swept size
# One panel per scene: render + readback time (median, log) against the mean
# absolute error in 8-bit levels (log); colour = shade model, filled circles
# 1 sample, open triangles 4 samples, auto ringed in black, the front a
# staircase (what the fastest setting at each time budget achieves).
if (!exists("size")) size = 256
if (!exists("dir")) dir = "docs/sweep"
sweep = dir."/sweep.csv"
front = dir."/front.csv"

set terminal pngcairo size 1400,1050 font "DejaVu Sans,11"
set output dir.(size == 256 ? "/pareto.png" : sprintf("/pareto-%d.png", size))
set datafile separator ","
set key top right font ",9" spacing 0.9
set logscale xy
set grid xtics ytics mxtics mytics lc rgb "#dddddd"
set xlabel "render + readback, median (ms)"
set ylabel "mean |error| vs reference (8-bit levels)"

shades = "flat smooth phong"
colour(i) = i == 1 ? "#d62728" : (i == 2 ? "#1f77b4" : "#2ca02c")
is(scene, shade, samples) = strcol(1) eq scene && $2 == size && strcol(4) eq shade && $3 == samples
err(x) = x > 0.001 ? x : 0.001

set multiplot layout 2,2 title sprintf("glint speed vs accuracy, %dx%d, Mesa llvmpipe, 2 cores", size, size)
do for [scene in "sphere spotlight teddy torus8"] {
  set title scene
  plot \
    for [i=1:3] sweep using (is(scene, word(shades, i), 1) ? $10 : NaN):(err($13)) \
      with points pt 7 ps 1.1 lc rgb colour(i) title word(shades, i)." 1×", \
    for [i=1:3] sweep using (is(scene, word(shades, i), 4) ? $10 : NaN):(err($13)) \
      with points pt 8 ps 1.3 lc rgb colour(i) title word(shades, i)." 4×", \
    sweep using ((strcol(1) eq scene && $2 == size && $7 == 1) ? $10 : NaN):(err($13)) \
      with points pt 6 ps 2.6 lw 1.5 lc rgb "black" title "auto", \
    front using ((strcol(1) eq scene && $2 == size) ? $10 : NaN):(err($13)) \
      with steps lw 1.5 dt 2 lc rgb "#444444" title "Pareto front"
}
unset multiplot

# The Pareto plots of the speed-accuracy sweep (docs/ACCURACY.md, "The measured trade: the sweep").
# From the repository root, after build/bench/sweep/glint_sweep --out docs/sweep:
#   gnuplot bench/sweep/pareto.gp                               # 256x256, in process
#   gnuplot -e "time='http'" bench/sweep/pareto.gp              # 256x256, over HTTP
#   gnuplot -e "size=128" bench/sweep/pareto.gp                 # another swept size
# One panel per scene: time (median, log) against the mean absolute error in
# 8-bit levels (log); colour = shade model, filled circles 1 sample, open
# triangles 4 samples, auto ringed in black, the front a staircase (what the
# fastest setting at each time budget achieves). time='call' (the default) is
# Renderer::render() in process (render + readback); time='http' is POST
# /v1/render end to end (render, readback, PNG encode, the server, loopback).
if (!exists("size")) size = 256
if (!exists("dir")) dir = "docs/sweep"
if (!exists("time")) time = "call"
http = time eq "http"
sweep = dir."/sweep.csv"
front = dir.(http ? "/front-http.csv" : "/front.csv")
tcol = http ? 18 : 10  # sweep.csv's http_ms or call_ms

set terminal pngcairo size 1400,1050 font "DejaVu Sans,11"
set output dir.sprintf("/pareto%s%s.png", http ? "-http" : "", size == 256 ? "" : sprintf("-%d", size))
set datafile separator ","
set key top right font ",9" spacing 0.9
set logscale xy
set grid xtics ytics mxtics mytics lc rgb "#dddddd"
set xlabel http ? "POST /v1/render end to end, median (ms)" : "render + readback in process, median (ms)"
set ylabel "mean |error| vs reference (8-bit levels)"

shades = "flat smooth phong"
colour(i) = i == 1 ? "#d62728" : (i == 2 ? "#1f77b4" : "#2ca02c")
is(scene, shade, samples) = strcol(1) eq scene && $2 == size && strcol(4) eq shade && $3 == samples
err(v) = v > 0.001 ? v : 0.001

set multiplot layout 2,2 title sprintf("glint speed vs accuracy, %dx%d, %s, Mesa llvmpipe, 2 cores", \
    size, size, http ? "over HTTP" : "in process")
do for [scene in "sphere spotlight teddy torus8"] {
  set title scene
  plot \
    for [i=1:3] sweep using (is(scene, word(shades, i), 1) ? column(tcol) : NaN):(err($13)) \
      with points pt 7 ps 1.1 lc rgb colour(i) title word(shades, i)." 1×", \
    for [i=1:3] sweep using (is(scene, word(shades, i), 4) ? column(tcol) : NaN):(err($13)) \
      with points pt 8 ps 1.3 lc rgb colour(i) title word(shades, i)." 4×", \
    sweep using ((strcol(1) eq scene && $2 == size && $7 == 1) ? column(tcol) : NaN):(err($13)) \
      with points pt 6 ps 2.6 lw 1.5 lc rgb "black" title "auto", \
    front using ((strcol(1) eq scene && $2 == size) ? column(tcol) : NaN):(err($13)) \
      with steps lw 1.5 dt 2 lc rgb "#444444" title "Pareto front"
}
unset multiplot

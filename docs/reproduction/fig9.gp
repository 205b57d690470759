# gnuplot script written by vibropiston analyze; run it in this directory
set terminal pngcairo size 960,640 enhanced font 'DejaVu Sans,12'
set grid
set key outside right
$d0 << EOD
0.0591 0.500813252216 0.0171529568854
0.1164 0.663497793136 0.019706018245
0.1719 0.826316850097 0.0234679660505
0.2256 0.921779880407 0.0273946997447
0.2775 1.07262314604 0.0310735491543
EOD
$d1 << EOD
0.0591 0.500813252216 0.0256858847582
0.1164 0.663497793136 0.0249624592147
0.1719 0.826316850097 0.0234679660505
0.2256 0.921779880407 0.0354417447884
0.2775 1.07262314604 0.0310735491543
EOD
$d2 << EOD
0.0591 0.480574624779 0.0158165304436
0.1164 0.647298311601 0.018992134373
0.1719 0.822844325737 0.0237530552244
0.2256 0.898284232936 0.026534351765
0.2775 1.06871722458 0.0319745337745
EOD
$d3 << EOD
0.0591 0.480574624779 0.0158165304436
0.1164 0.647298311601 0.0191544572922
0.1719 0.822844325737 0.0238798173894
0.2256 0.898284232936 0.026534351765
0.2775 1.06871722458 0.0319745337745
EOD
reset
set terminal pngcairo size 960,680 enhanced font 'DejaVu Sans,12'
set grid
set key below
set output "fig9_plateau.png"
set title "plateau b of T_{eff}/T_P against 1 - α^2 (bars: stat, stat + sys)"
set xlabel "1 - α^2"
set ylabel "b"
set autoscale xfix
set offsets graph 0.03, graph 0.03, 0, 0
plot $d0 using 1:2:3 with yerrorlines lt 1 lw 1.5 title "α_P = 0.99 (fit)", \
     $d1 using 1:2:3 with yerrorbars lt 1 pt 0 lw 0.8 notitle, \
     $d2 using 1:2:3 with yerrorlines lt 2 lw 1.5 title "α_P = 0.99 (model-free)", \
     $d3 using 1:2:3 with yerrorbars lt 2 pt 0 lw 0.8 notitle, \
     0.354195413+2.607480068*x with lines dt 2 lc 1 title "line, α_P = 0.99 (fit)", \
     0.3313108638+2.659229559*x with lines dt 2 lc 2 title "line, α_P = 0.99 (model-free)"
unset output

# gnuplot script written by vibropiston analyze; run it in this directory
set terminal pngcairo size 960,640 enhanced font 'DejaVu Sans,12'
set grid
set key outside right
$d0 << EOD
0.0591 0.503796640554 0.0164173837851
0.1164 0.662157823384 0.0192127393722
0.1719 0.824296674337 0.0260648097228
0.2256 0.921689695739 0.0273380330648
0.2775 1.06944521356 0.0304470823947
EOD
$d1 << EOD
0.0591 0.503796640554 0.0241798724223
0.1164 0.662157823384 0.0246855982402
0.1719 0.824296674337 0.0261347846831
0.2256 0.921689695739 0.0349119391539
0.2775 1.06944521356 0.0304470823947
EOD
$d2 << EOD
0.0591 0.484875666645 0.0150553305073
0.1164 0.64580746384 0.0184944451999
0.1719 0.822028849984 0.0260362044686
0.2256 0.898928967634 0.0264724904689
0.2775 1.06422002299 0.0309607509618
EOD
$d3 << EOD
0.0591 0.484875666645 0.0150553305073
0.1164 0.64580746384 0.0184944451999
0.1719 0.822028849984 0.0261062561023
0.2256 0.898928967634 0.0264724904689
0.2775 1.06422002299 0.0309607509618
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
     0.3569944594+2.58008921*x with lines dt 2 lc 1 title "line, α_P = 0.99 (fit)", \
     0.3356663284+2.623576527*x with lines dt 2 lc 2 title "line, α_P = 0.99 (model-free)"
unset output

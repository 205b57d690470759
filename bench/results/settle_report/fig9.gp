# gnuplot script written by vibropiston analyze; run it in this directory
set terminal pngcairo size 960,640 enhanced font 'DejaVu Sans,12'
set grid
set key outside right
$d0 << EOD
0.1164 0.641316717372 0.00575263974611
0.1719 0.814173121567 0.0064634418731
0.2256 0.969202274558 0.00673914890552
0.2775 1.11205000613 0.00767406982142
EOD
$d1 << EOD
0.1164 0.641316717372 0.00890855475917
0.1719 0.814173121567 0.00897357157469
0.2256 0.969202274558 0.0078216437187
0.2775 1.11205000613 0.00813773341904
EOD
$d2 << EOD
0.1164 0.656902098207 0.0068191110281
0.1719 0.812090462361 0.00676881801551
0.2256 0.962389484053 0.00710163545652
0.2775 1.08411024293 0.00751839903784
EOD
$d3 << EOD
0.1164 0.656902098207 0.0118886593695
0.1719 0.812090462361 0.00967928415602
0.2256 0.962389484053 0.0109809953733
0.2775 1.08411024293 0.00844141574995
EOD
$d4 << EOD
0.1164 0.634551445392 0.00416082463613
0.1719 0.808040609496 0.00539125021881
0.2256 0.965452024909 0.00632298345139
0.2775 1.10994919563 0.00738114139251
EOD
$d5 << EOD
0.1164 0.634551445392 0.00440301417757
0.1719 0.808040609496 0.00557662273977
0.2256 0.965452024909 0.0068619631987
0.2775 1.10994919563 0.008148161348
EOD
$d6 << EOD
0.1164 0.64720038765 0.00548095447827
0.1719 0.805255103075 0.00518895197548
0.2256 0.954115818147 0.0062716286032
0.2775 1.08067201585 0.00710748043568
EOD
$d7 << EOD
0.1164 0.64720038765 0.00576958320651
0.1719 0.805255103075 0.00537535637822
0.2256 0.954115818147 0.00649178897163
0.2775 1.08067201585 0.00754955322969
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
plot $d0 using 1:2:3 with yerrorlines lt 1 lw 1.5 title "α_P = 0.8 (fit)", \
     $d1 using 1:2:3 with yerrorbars lt 1 pt 0 lw 0.8 notitle, \
     $d2 using 1:2:3 with yerrorlines lt 2 lw 1.5 title "α_P = 0.99 (fit)", \
     $d3 using 1:2:3 with yerrorbars lt 2 pt 0 lw 0.8 notitle, \
     $d4 using 1:2:3 with yerrorlines lt 3 lw 1.5 title "α_P = 0.8 (model-free)", \
     $d5 using 1:2:3 with yerrorbars lt 3 pt 0 lw 0.8 notitle, \
     $d6 using 1:2:3 with yerrorlines lt 4 lw 1.5 title "α_P = 0.99 (model-free)", \
     $d7 using 1:2:3 with yerrorbars lt 4 pt 0 lw 0.8 notitle, \
     0.3036751368+2.934630016*x with lines dt 2 lc 1 title "line, α_P = 0.8 (fit)", \
     0.3499314889+2.67437919*x with lines dt 2 lc 2 title "line, α_P = 0.99 (fit)", \
     0.2908302494+2.975845241*x with lines dt 2 lc 3 title "line, α_P = 0.8 (model-free)", \
     0.33534208+2.71405447*x with lines dt 2 lc 4 title "line, α_P = 0.99 (model-free)"
unset output

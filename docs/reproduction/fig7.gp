# gnuplot script written by vibropiston analyze; run it in this directory
set terminal pngcairo size 960,640 enhanced font 'DejaVu Sans,12'
set grid
set key outside right
$d0 << EOD
24 1.68495014485 0.0560252588817
36 1.9944743232 0.0641473010623
60 2.44684179439 0.093197244829
90 3.26866730954 0.120504117267
120 3.48358177967 0.130327216515
150 4.50234015007 0.166624346895
EOD
$d1 << EOD
24 1.33603419521 0.0383221006367
36 1.32794351059 0.0385092910447
60 1.56166426782 0.0506790879055
90 1.79454948054 0.0632958457244
120 1.91284552215 0.0640638581997
150 2.19616247398 0.0758206851236
EOD
$d2 << EOD
24 1.02662059092 0.0278184221747
36 0.972212089509 0.0297280279186
60 0.969876027367 0.0287668659659
90 1.00420137617 0.0312621564977
120 1.05731044441 0.0281894056063
150 1.04973516671 0.0369291802563
EOD
$d3 << EOD
24 0.863483555091 0.0262588566964
36 0.916851463577 0.0282915402899
60 0.841905242138 0.026041452352
90 0.80877438601 0.0295068128865
120 0.774913990195 0.0274407229617
150 0.741935353749 0.0296468381647
EOD
reset
set terminal pngcairo size 960,680 enhanced font 'DejaVu Sans,12'
set grid
set key below
set output "fig7_TP_over_TL.png"
set title "T_P/T_L against M/m for several alpha (alpha_P = 0.99) (the research's Fig. 5)"
set xlabel "M/m"
set ylabel "T_P/T_L"
set logscale x
set xtics (30, 40, 50, 60, 80, 100, 150)
set mxtics 10
set autoscale xfix
set offsets graph 0.03, graph 0.03, 0, 0
plot $d0 using 1:2:3 with yerrorlines lt 1 lw 1.5 title "α = 0.85, α_P = 0.99", \
     $d1 using 1:2:3 with yerrorlines lt 2 lw 1.5 title "α = 0.9, α_P = 0.99", \
     $d2 using 1:2:3 with yerrorlines lt 3 lw 1.5 title "α = 0.95, α_P = 0.99", \
     $d3 using 1:2:3 with yerrorlines lt 4 lw 1.5 title "α = 0.98, α_P = 0.99"
unset output

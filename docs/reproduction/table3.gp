# gnuplot script written by vibropiston analyze; run it in this directory
set terminal pngcairo size 960,640 enhanced font 'DejaVu Sans,12'
set grid
set key outside right
$d0 << EOD
24 0.275191487228 0.0645198583027
60 0.15226059017 0.0786195788165
120 0.0609813760994 0.067274124598
EOD
$d1 << EOD
24 0.369235571565 0.0555367539386
60 0.219295536021 0.0654042834858
120 0.0604289047002 0.0548286199162
EOD
$d2 << EOD
24 0.183947498476 0.0480044799522
60 0.00806970308201 0.0564674871841
120 0.11897413733 0.0670905216542
EOD
$d3 << EOD
24 0.222082188541 0.0688327828328
60 0.159189744299 0.0585081997438
120 0.0911996456396 0.0682539235468
EOD
reset
set terminal pngcairo size 960,680 enhanced font 'DejaVu Sans,12'
set grid
set key below
set output "table3_ell3.png"
set title "<ℓ^3> against M/m"
set xlabel "M/m"
set ylabel "<ℓ^3>"
set logscale x
set xtics (30, 40, 50, 60, 80, 100)
set mxtics 10
set autoscale xfix
set offsets graph 0.03, graph 0.03, 0, 0
plot $d0 using 1:2:3 with yerrorlines lt 1 lw 1.5 title "α = 0.94, α_P = 0.8", \
     $d1 using 1:2:3 with yerrorlines lt 2 lw 1.5 title "α = 0.94, α_P = 0.99", \
     $d2 using 1:2:3 with yerrorlines lt 3 lw 1.5 title "α = 0.98, α_P = 0.8", \
     $d3 using 1:2:3 with yerrorlines lt 4 lw 1.5 title "α = 0.98, α_P = 0.99", \
     0 with lines dt 2 lc rgb 'black' title 'Gaussian'
unset output
$d4 << EOD
24 3.216059369 0.150040709195
60 3.23787900138 0.146273757677
120 3.04466444734 0.162944279737
EOD
$d5 << EOD
24 3.09595410436 0.118308803571
60 3.12732062519 0.129635172279
120 2.94026472347 0.0993312053674
EOD
$d6 << EOD
24 2.91622072194 0.0773932088247
60 3.08334405363 0.0882684425468
120 2.96146493259 0.137988541269
EOD
$d7 << EOD
24 3.0988478293 0.229580937227
60 3.06940007154 0.12689809942
120 2.90602250016 0.126418602301
EOD
reset
set terminal pngcairo size 960,680 enhanced font 'DejaVu Sans,12'
set grid
set key below
set output "table3_ell4.png"
set title "<ℓ^4> against M/m"
set xlabel "M/m"
set ylabel "<ℓ^4>"
set logscale x
set xtics (30, 40, 50, 60, 80, 100)
set mxtics 10
set autoscale xfix
set offsets graph 0.03, graph 0.03, 0, 0
plot $d4 using 1:2:3 with yerrorlines lt 1 lw 1.5 title "α = 0.94, α_P = 0.8", \
     $d5 using 1:2:3 with yerrorlines lt 2 lw 1.5 title "α = 0.94, α_P = 0.99", \
     $d6 using 1:2:3 with yerrorlines lt 3 lw 1.5 title "α = 0.98, α_P = 0.8", \
     $d7 using 1:2:3 with yerrorlines lt 4 lw 1.5 title "α = 0.98, α_P = 0.99", \
     3 with lines dt 2 lc rgb 'black' title 'Gaussian'
unset output

# gnuplot script written by vibropiston analyze; run it in this directory
set terminal pngcairo size 960,640 enhanced font 'DejaVu Sans,12'
set grid
set key outside right
$d0 << EOD
24 0.28970900016 0.0821980765681
60 0.117355250027 0.0724359869929
120 0.0543312590479 0.0693980726353
EOD
$d1 << EOD
24 0.312394115609 0.059701861328
60 0.208277605627 0.0410863553938
120 0.237898513669 0.0513732434949
EOD
$d2 << EOD
24 0.204751781699 0.057108396592
60 0.118612697889 0.0593065135962
120 0.0179834866336 0.0518781517417
EOD
$d3 << EOD
24 0.289936155318 0.0709523215036
60 0.219719388142 0.0665237139421
120 -0.00195776851973 0.0919921131993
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
set xtics (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000)
set autoscale xfix
set offsets graph 0.03, graph 0.03, 0, 0
plot $d0 using 1:2:3 with yerrorlines lt 1 lw 1.5 title "α = 0.94, α_P = 0.8", \
     $d1 using 1:2:3 with yerrorlines lt 2 lw 1.5 title "α = 0.94, α_P = 0.99", \
     $d2 using 1:2:3 with yerrorlines lt 3 lw 1.5 title "α = 0.98, α_P = 0.8", \
     $d3 using 1:2:3 with yerrorlines lt 4 lw 1.5 title "α = 0.98, α_P = 0.99", \
     0 with lines dt 2 lc rgb 'black' title 'Gaussian'
unset output
$d4 << EOD
24 3.22318148691 0.26683987474
60 3.17635798669 0.122581955564
120 3.04903405534 0.117535840415
EOD
$d5 << EOD
24 3.2011240405 0.160645036999
60 2.9580633816 0.0727887953916
120 2.99416989657 0.104529848527
EOD
$d6 << EOD
24 3.05499897867 0.117225016277
60 3.1371599451 0.0937241178339
120 2.93372486863 0.0928618731666
EOD
$d7 << EOD
24 3.23791158504 0.211744154083
60 3.10987487514 0.138812075668
120 3.08485596852 0.185303707319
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
set xtics (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000)
set autoscale xfix
set offsets graph 0.03, graph 0.03, 0, 0
plot $d4 using 1:2:3 with yerrorlines lt 1 lw 1.5 title "α = 0.94, α_P = 0.8", \
     $d5 using 1:2:3 with yerrorlines lt 2 lw 1.5 title "α = 0.94, α_P = 0.99", \
     $d6 using 1:2:3 with yerrorlines lt 3 lw 1.5 title "α = 0.98, α_P = 0.8", \
     $d7 using 1:2:3 with yerrorlines lt 4 lw 1.5 title "α = 0.98, α_P = 0.99", \
     3 with lines dt 2 lc rgb 'black' title 'Gaussian'
unset output

# gnuplot script written by vibropiston analyze; run it in this directory
set terminal pngcairo size 960,640 enhanced font 'DejaVu Sans,12'
set grid
set key outside right
$d0 << EOD
20 1.03988409764 0.0141894370137
40 1.04589706255 0.0168134073131
80 1.0100232833 0.0167810593769
160 1.02854450634 0.0182335591742
320 0.955610750004 0.0178114162585
EOD
$d1 << EOD
20 1.03988409764 0.0141894370137
40 1.04589706255 0.0191361508355
80 1.0100232833 0.0168584381137
160 1.02854450634 0.0196245357386
320 0.955610750004 0.0178114162585
EOD
$d2 << EOD
20 1.03072214172 0.0183836323456
40 1.03619889772 0.0164966017026
80 1.0083055266 0.0167706960972
160 1.03601694872 0.0183204899643
320 0.958295925343 0.0183084750508
EOD
$d3 << EOD
20 1.03072214172 0.047756288391
40 1.03619889772 0.019787740596
80 1.0083055266 0.0175437737362
160 1.03601694872 0.018748069932
320 0.958295925343 0.0263353571257
EOD
$d4 << EOD
20 1.00366907161 0.00788048555814
40 1.00669834764 0.00933393282398
80 1.0129099799 0.0126513568244
160 1.02858408985 0.0149018891945
320 0.96057957991 0.0155887227581
EOD
$d5 << EOD
20 1.00213599834 0.00356389956042
40 1.00452338151 0.00276917796703
80 0.998804511221 0.00216300602529
160 1.00146311296 0.00174465023512
320 1.00068551749 0.00168166733728
EOD
reset
set terminal pngcairo size 960,680 enhanced font 'DejaVu Sans,12'
set grid
set key below
set output "fdt_Teff.png"
set title "equilibrium: T_{eff}/T_w, T_P/T_w, T_L/T_w (all 1; bars: stat, stat + sys)"
set xlabel "M/m"
set ylabel "temperature / T_w"
set logscale x
set xtics (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000)
set autoscale xfix
set offsets graph 0.03, graph 0.03, 0, 0
plot $d0 using 1:2:3 with yerrorlines lt 1 lw 1.5 title "T_{eff}/T_w (fit)", \
     $d1 using 1:2:3 with yerrorbars lt 1 pt 0 lw 0.8 notitle, \
     $d2 using 1:2:3 with yerrorlines lt 2 lw 1.5 title "T_{eff}/T_w (model-free)", \
     $d3 using 1:2:3 with yerrorbars lt 2 pt 0 lw 0.8 notitle, \
     $d4 using 1:2:3 with yerrorlines lt 3 lw 1.5 title "T_P/T_w", \
     $d5 using 1:2:3 with yerrorlines lt 4 lw 1.5 title "T_L/T_w", \
     1 with lines dt 2 lc rgb 'black' title 'T_w'
unset output

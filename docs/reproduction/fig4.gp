# gnuplot script written by vibropiston analyze; run it in this directory
set terminal pngcairo size 960,640 enhanced font 'DejaVu Sans,12'
set grid
set key outside right
$d0 << EOD
10 0.214942692323 0.0047701638309
14 0.214107829743 0.00478793748081
20 0.204999643646 0.00424677807575
28 0.210195756906 0.00393488073258
40 0.217608560312 0.00436991969709
57 0.210865890857 0.00428419235706
80 0.214494543187 0.00472102561301
EOD
reset
set terminal pngcairo size 960,680 enhanced font 'DejaVu Sans,12'
set grid
set key below
set output "fig4_sigma_star.png"
set title "σ*_Z against v_W (dilute limit: constant)"
set xlabel "v_W"
set ylabel "σ*_Z = σ_Z g_0/v_W^2"
set logscale x
set xtics (10, 15, 20, 30, 40, 50, 60, 80)
set mxtics 10
set autoscale xfix
set offsets graph 0.03, graph 0.03, 0, 0
plot $d0 using 1:2:3 with yerrorlines lt 1 lw 1.5 title "σ*_Z"
unset output
$d1 << EOD
10 4.91867358334 0.00795623726958
14 4.86843498631 0.0103714724701
20 4.8245903385 0.0103555858932
28 4.83327109106 0.00925360033549
40 4.80826863592 0.00924936096106
57 4.80497537702 0.00945471686818
80 4.80600885155 0.00913966561551
EOD
reset
set terminal pngcairo size 960,680 enhanced font 'DejaVu Sans,12'
set grid
set key below
set output "fig4_L_star.png"
set title "L* against v_W (dilute limit: constant)"
set xlabel "v_W"
set ylabel "L* = L g_0/v_W^2"
set logscale x
set xtics (10, 15, 20, 30, 40, 50, 60, 80)
set mxtics 10
set autoscale xfix
set offsets graph 0.03, graph 0.03, 0, 0
plot $d1 using 1:2:3 with yerrorlines lt 1 lw 1.5 title "L*"
unset output

# gnuplot script written by vibropiston analyze; run it in this directory
set terminal pngcairo size 960,640 enhanced font 'DejaVu Sans,12'
set grid
set key outside right
$d0 << EOD
10 0.209339416601 0.00346678355266
14 0.20657117834 0.00408243354769
20 0.212957014569 0.00511482601809
28 0.216932973322 0.00470906755543
40 0.210315666148 0.00375947630558
57 0.215491288365 0.00526765502303
80 0.213891351317 0.00408032042359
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
set xtics (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000)
set autoscale xfix
set offsets graph 0.03, graph 0.03, 0, 0
plot $d0 using 1:2:3 with yerrorlines lt 1 lw 1.5 title "σ*_Z"
unset output
$d1 << EOD
10 4.93830828286 0.00824708251594
14 4.85481133596 0.00841720670756
20 4.83359559787 0.00980987708219
28 4.81859776721 0.00908154243665
40 4.81603500468 0.00895727130309
57 4.81318797164 0.0106068890595
80 4.80426858582 0.00913982601371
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
set xtics (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000)
set autoscale xfix
set offsets graph 0.03, graph 0.03, 0, 0
plot $d1 using 1:2:3 with yerrorlines lt 1 lw 1.5 title "L*"
unset output

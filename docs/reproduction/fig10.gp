# gnuplot script written by vibropiston analyze; run it in this directory
set terminal pngcairo size 960,640 enhanced font 'DejaVu Sans,12'
set grid
set key outside right
$d0 << EOD
10 0.0343942446086 0.000876921425388
15 0.0255761789199 0.000620737584027
24 0.017958813579 0.000400249889511
36 0.0133575569171 0.000265031560841
60 0.00927552861959 0.000148598842317
90 0.00688758788988 8.62348999685e-05
150 0.0047614650444 4.08716861876e-05
240 0.00336036098548 2.51123805242e-05
EOD
$d1 << EOD
10 0.0313328967352 0.00108779778415
15 0.0232453539369 0.000248779243649
24 0.0166999645395 0.000138654845204
36 0.0128217022877 9.88170312493e-05
60 0.00938690802136 5.15103274032e-05
90 0.00714664181535 3.40408998273e-05
150 0.00506514168765 1.5867427506e-05
240 0.0036357555647 3.30368683726e-05
EOD
reset
set terminal pngcairo size 960,680 enhanced font 'DejaVu Sans,12'
set grid
set key below
set output "fig10_kappa.png"
set title "κ = -(m/L) dL/dM against M/m (fit and model-free dL/dM)"
set xlabel "M/m"
set ylabel "κ"
set logscale x
set xtics (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000)
set logscale y
set autoscale xfix
set offsets graph 0.03, graph 0.03, 0, 0
plot $d0 using 1:2:3 with yerrorlines lw 1.5 title "α = 0.95, α_P = 0.99 (fit)", \
     $d1 using 1:2:3 with yerrorlines lw 1.5 title "α = 0.95, α_P = 0.99 (model-free)", \
     0.1913478049*x**(-0.7371772102) with lines dt 3 lc 1 title "power law (fit)", \
     0.1384709028*x**(-0.6602195367) with lines dt 3 lc 2 title "power law (model-free)", \
     0.202365279*x**(-0.75) with lines dt 2 lc rgb 'black' title '(M/m)^{-3/4}'
unset output
$d2 << EOD
10 0.0379824887075 0.00183099054259
15 0.0276386526286 0.001524277435
24 0.020006017349 0.00112037568703
36 0.0138949113 0.000781549586476
60 0.0099697201507 0.0006145662886
90 0.00707962982599 0.000441785616985
150 0.00465182004945 0.000291366771664
240 0.00318905875463 0.000195867281557
EOD
$d3 << EOD
10 0.0398854995371 0.00226476511715
15 0.0290234132659 0.00182221451772
24 0.0210083652459 0.00133474047996
36 0.0145910786018 0.000930181835141
60 0.0104692262668 0.000717750531965
90 0.00743433570984 0.000514764101572
150 0.00488488702933 0.000339261155013
240 0.00334883799903 0.000228913526273
EOD
reset
set terminal pngcairo size 960,680 enhanced font 'DejaVu Sans,12'
set grid
set key below
set output "fig10_ratio.png"
set title "σ_Z^2 m g_0/(L b T_P) against M/m"
set xlabel "M/m"
set ylabel "σ_Z^2 m g_0 / (L b T_P)"
set logscale x
set xtics (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000)
set logscale y
set autoscale xfix
set offsets graph 0.03, graph 0.03, 0, 0
plot $d2 using 1:2:3 with yerrorlines lw 1.5 title "α = 0.95, α_P = 0.99 (fit)", \
     $d3 using 1:2:3 with yerrorlines lw 1.5 title "α = 0.95, α_P = 0.99 (model-free)"
unset output

# springopt report: stage 1: n x material: A_w against n, one line per material
# Re-plot from this folder: gnuplot stage1-n-material-Aw.gp  (writes stage1-n-material-Aw.png and stage1-n-material-Aw.svg)
set encoding utf8
set terminal pngcairo size 1100,700 enhanced font "DejaVu Sans,12" background rgb 'white'
set output "stage1-n-material-Aw.png"
set tmargin 5.3
set label 901 "A_w against n, one line per material" at screen 0.5, screen 1 center offset 0,-1.3 font ',15'
set label 902 "problem zhang2020, stage 1: n x material (42 designs); fixed R=0.02 m, r=0.0015 m, H0=0.105 m" at screen 0.5, screen 1 center offset 0,-2.6 noenhanced font ',10'
set label 903 "model: dx_form=paper, coil_integral=closed_form, ny=24, ntheta=32, tol=1e-05, max_depth=14" at screen 0.5, screen 1 center offset 0,-3.85 noenhanced font ',10'
set xlabel "n (active coils)"
set ylabel "A_w, workspace area [m·rad]"
set format y '%.4g'
set grid lc rgb '#dddddd'
set key outside right top Left reverse spacing 1.2
set offsets graph 0.04, graph 0.04, graph 0.06, graph 0.06
set xtics ("5" 5, "8" 8, "10" 10, "13" 13, "16" 16, "20" 20, "25" 25)
set format x '%.5g'
plot 'stage1-n-material.dat' index 0 using 1:2 with linespoints lw 2 pt 7 ps 1.2 lc rgb '#1f77b4' title "material 1 (E/G = 206/78.5 GPa)" noenhanced, \
  'stage1-n-material.dat' index 1 using 1:2 with linespoints lw 2 pt 5 ps 1.2 lc rgb '#ff7f0e' title "material 2 (E/G = 185/70 GPa)" noenhanced, \
  'stage1-n-material.dat' index 2 using 1:2 with linespoints lw 2 pt 9 ps 1.2 lc rgb '#2ca02c' title "material 3 (E/G = 195/73 GPa)" noenhanced, \
  'stage1-n-material.dat' index 3 using 1:2 with linespoints lw 2 pt 11 ps 1.2 lc rgb '#9467bd' title "material 4 (E/G = 93.1/40.2 GPa)" noenhanced, \
  'stage1-n-material.dat' index 4 using 1:2 with linespoints lw 2 pt 13 ps 1.2 lc rgb '#8c564b' title "material 5 (E/G = 129.4/42.1 GPa)" noenhanced, \
  'stage1-n-material.dat' index 5 using 1:2 with linespoints lw 2 pt 15 ps 1.2 lc rgb '#e377c2' title "material 6 (E/G = 195/81.5 GPa)" noenhanced, \
  'stage1-n-material.dat' index 0 using 1:($6 > 0.5 ? NaN : $2) with points pt 2 ps 2 lw 2 lc rgb 'black' title 'not admissible', \
  'stage1-n-material.dat' index 1 using 1:($6 > 0.5 ? NaN : $2) with points pt 2 ps 2 lw 2 lc rgb 'black' notitle, \
  'stage1-n-material.dat' index 2 using 1:($6 > 0.5 ? NaN : $2) with points pt 2 ps 2 lw 2 lc rgb 'black' notitle, \
  'stage1-n-material.dat' index 3 using 1:($6 > 0.5 ? NaN : $2) with points pt 2 ps 2 lw 2 lc rgb 'black' notitle, \
  'stage1-n-material.dat' index 4 using 1:($6 > 0.5 ? NaN : $2) with points pt 2 ps 2 lw 2 lc rgb 'black' notitle, \
  'stage1-n-material.dat' index 5 using 1:($6 > 0.5 ? NaN : $2) with points pt 2 ps 2 lw 2 lc rgb 'black' notitle, \
  'stage1-n-material.dat' index 6 using 1:2 with points pt 3 ps 3 lw 2.5 lc rgb '#d62728' title "selected in this stage: #4" noenhanced
set output
set terminal svg size 1100,700 dynamic enhanced font "DejaVu Sans,12" background rgb 'white'
set output "stage1-n-material-Aw.svg"
replot
set output

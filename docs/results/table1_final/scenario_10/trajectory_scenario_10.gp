set terminal pngcairo size 1680,1380 noenhanced font 'sans,10'
set output 'docs/results/table1_final/scenario_10/trajectory_scenario_10.png'
set datafile separator ','
set size ratio -1
unset key
set xrange [-1:1]
set yrange [-1:1]
set multiplot layout 3,4 rowsfirst title 'scenario_10, evaluation seed #0' font 'sans,13'
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.718962,-0.516327 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at -0.195933,-0.840758 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.22368,-0.869075 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at 0.660146,-0.476896 size 0.03 fs empty border lc rgb 'black'
set object 11 circle at 0.847271,0.0444702 size 0.03 fs empty border lc rgb 'black'
set object 12 circle at 0.727964,0.502157 size 0.03 fs empty border lc rgb 'black'
set object 13 circle at 0.332725,0.793077 size 0.03 fs empty border lc rgb 'black'
set object 14 circle at -0.214941,0.836726 size 0.03 fs empty border lc rgb 'black'
set object 15 circle at -0.689864,0.411236 size 0.03 fs empty border lc rgb 'black'
set title 'apf (success, 714 steps, 0 coll.)'
plot for [i=0:9] 'docs/results/table1_final/scenario_10/trajectory_scenario_10_apf.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.681838,0.5741
0.251036,0.819304
-0.34661,0.799798
-0.679475,0.432333
-0.817111,0.0601728
-0.653225,-0.479527
-0.259103,-0.809444
0.191493,-0.86199
0.671287,-0.461593
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.718962,-0.516327 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at -0.195933,-0.840758 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.22368,-0.869075 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at 0.660146,-0.476896 size 0.03 fs empty border lc rgb 'black'
set object 11 circle at 0.847271,0.0444702 size 0.03 fs empty border lc rgb 'black'
set object 12 circle at 0.727964,0.502157 size 0.03 fs empty border lc rgb 'black'
set object 13 circle at 0.332725,0.793077 size 0.03 fs empty border lc rgb 'black'
set object 14 circle at -0.214941,0.836726 size 0.03 fs empty border lc rgb 'black'
set object 15 circle at -0.689864,0.411236 size 0.03 fs empty border lc rgb 'black'
set title 'orca (success, 465 steps, 0 coll.)'
plot for [i=0:9] 'docs/results/table1_final/scenario_10/trajectory_scenario_10_orca.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.681838,0.5741
0.251036,0.819304
-0.34661,0.799798
-0.679475,0.432333
-0.817111,0.0601728
-0.653225,-0.479527
-0.259103,-0.809444
0.191493,-0.86199
0.671287,-0.461593
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.718962,-0.516327 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at -0.195933,-0.840758 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.22368,-0.869075 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at 0.660146,-0.476896 size 0.03 fs empty border lc rgb 'black'
set object 11 circle at 0.847271,0.0444702 size 0.03 fs empty border lc rgb 'black'
set object 12 circle at 0.727964,0.502157 size 0.03 fs empty border lc rgb 'black'
set object 13 circle at 0.332725,0.793077 size 0.03 fs empty border lc rgb 'black'
set object 14 circle at -0.214941,0.836726 size 0.03 fs empty border lc rgb 'black'
set object 15 circle at -0.689864,0.411236 size 0.03 fs empty border lc rgb 'black'
set title 'ppo_s1 (success, 580 steps, 45 coll.)'
plot for [i=0:9] 'docs/results/table1_final/scenario_10/trajectory_scenario_10_ppo_s1.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.681838,0.5741
0.251036,0.819304
-0.34661,0.799798
-0.679475,0.432333
-0.817111,0.0601728
-0.653225,-0.479527
-0.259103,-0.809444
0.191493,-0.86199
0.671287,-0.461593
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.718962,-0.516327 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at -0.195933,-0.840758 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.22368,-0.869075 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at 0.660146,-0.476896 size 0.03 fs empty border lc rgb 'black'
set object 11 circle at 0.847271,0.0444702 size 0.03 fs empty border lc rgb 'black'
set object 12 circle at 0.727964,0.502157 size 0.03 fs empty border lc rgb 'black'
set object 13 circle at 0.332725,0.793077 size 0.03 fs empty border lc rgb 'black'
set object 14 circle at -0.214941,0.836726 size 0.03 fs empty border lc rgb 'black'
set object 15 circle at -0.689864,0.411236 size 0.03 fs empty border lc rgb 'black'
set title 'ppo_s2 (success, 672 steps, 32 coll.)'
plot for [i=0:9] 'docs/results/table1_final/scenario_10/trajectory_scenario_10_ppo_s2.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.681838,0.5741
0.251036,0.819304
-0.34661,0.799798
-0.679475,0.432333
-0.817111,0.0601728
-0.653225,-0.479527
-0.259103,-0.809444
0.191493,-0.86199
0.671287,-0.461593
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.718962,-0.516327 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at -0.195933,-0.840758 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.22368,-0.869075 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at 0.660146,-0.476896 size 0.03 fs empty border lc rgb 'black'
set object 11 circle at 0.847271,0.0444702 size 0.03 fs empty border lc rgb 'black'
set object 12 circle at 0.727964,0.502157 size 0.03 fs empty border lc rgb 'black'
set object 13 circle at 0.332725,0.793077 size 0.03 fs empty border lc rgb 'black'
set object 14 circle at -0.214941,0.836726 size 0.03 fs empty border lc rgb 'black'
set object 15 circle at -0.689864,0.411236 size 0.03 fs empty border lc rgb 'black'
set title 'ppo_s3 (success, 498 steps, 22 coll.)'
plot for [i=0:9] 'docs/results/table1_final/scenario_10/trajectory_scenario_10_ppo_s3.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.681838,0.5741
0.251036,0.819304
-0.34661,0.799798
-0.679475,0.432333
-0.817111,0.0601728
-0.653225,-0.479527
-0.259103,-0.809444
0.191493,-0.86199
0.671287,-0.461593
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.718962,-0.516327 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at -0.195933,-0.840758 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.22368,-0.869075 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at 0.660146,-0.476896 size 0.03 fs empty border lc rgb 'black'
set object 11 circle at 0.847271,0.0444702 size 0.03 fs empty border lc rgb 'black'
set object 12 circle at 0.727964,0.502157 size 0.03 fs empty border lc rgb 'black'
set object 13 circle at 0.332725,0.793077 size 0.03 fs empty border lc rgb 'black'
set object 14 circle at -0.214941,0.836726 size 0.03 fs empty border lc rgb 'black'
set object 15 circle at -0.689864,0.411236 size 0.03 fs empty border lc rgb 'black'
set title 'sac_s1 (success, 479 steps, 4 coll.)'
plot for [i=0:9] 'docs/results/table1_final/scenario_10/trajectory_scenario_10_sac_s1.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.681838,0.5741
0.251036,0.819304
-0.34661,0.799798
-0.679475,0.432333
-0.817111,0.0601728
-0.653225,-0.479527
-0.259103,-0.809444
0.191493,-0.86199
0.671287,-0.461593
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.718962,-0.516327 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at -0.195933,-0.840758 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.22368,-0.869075 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at 0.660146,-0.476896 size 0.03 fs empty border lc rgb 'black'
set object 11 circle at 0.847271,0.0444702 size 0.03 fs empty border lc rgb 'black'
set object 12 circle at 0.727964,0.502157 size 0.03 fs empty border lc rgb 'black'
set object 13 circle at 0.332725,0.793077 size 0.03 fs empty border lc rgb 'black'
set object 14 circle at -0.214941,0.836726 size 0.03 fs empty border lc rgb 'black'
set object 15 circle at -0.689864,0.411236 size 0.03 fs empty border lc rgb 'black'
set title 'sac_s2 (success, 478 steps, 0 coll.)'
plot for [i=0:9] 'docs/results/table1_final/scenario_10/trajectory_scenario_10_sac_s2.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.681838,0.5741
0.251036,0.819304
-0.34661,0.799798
-0.679475,0.432333
-0.817111,0.0601728
-0.653225,-0.479527
-0.259103,-0.809444
0.191493,-0.86199
0.671287,-0.461593
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.718962,-0.516327 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at -0.195933,-0.840758 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.22368,-0.869075 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at 0.660146,-0.476896 size 0.03 fs empty border lc rgb 'black'
set object 11 circle at 0.847271,0.0444702 size 0.03 fs empty border lc rgb 'black'
set object 12 circle at 0.727964,0.502157 size 0.03 fs empty border lc rgb 'black'
set object 13 circle at 0.332725,0.793077 size 0.03 fs empty border lc rgb 'black'
set object 14 circle at -0.214941,0.836726 size 0.03 fs empty border lc rgb 'black'
set object 15 circle at -0.689864,0.411236 size 0.03 fs empty border lc rgb 'black'
set title 'sac_s3 (success, 508 steps, 0 coll.)'
plot for [i=0:9] 'docs/results/table1_final/scenario_10/trajectory_scenario_10_sac_s3.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.681838,0.5741
0.251036,0.819304
-0.34661,0.799798
-0.679475,0.432333
-0.817111,0.0601728
-0.653225,-0.479527
-0.259103,-0.809444
0.191493,-0.86199
0.671287,-0.461593
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.718962,-0.516327 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at -0.195933,-0.840758 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.22368,-0.869075 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at 0.660146,-0.476896 size 0.03 fs empty border lc rgb 'black'
set object 11 circle at 0.847271,0.0444702 size 0.03 fs empty border lc rgb 'black'
set object 12 circle at 0.727964,0.502157 size 0.03 fs empty border lc rgb 'black'
set object 13 circle at 0.332725,0.793077 size 0.03 fs empty border lc rgb 'black'
set object 14 circle at -0.214941,0.836726 size 0.03 fs empty border lc rgb 'black'
set object 15 circle at -0.689864,0.411236 size 0.03 fs empty border lc rgb 'black'
set title 'mact_s1 (success, 501 steps, 0 coll.)'
plot for [i=0:9] 'docs/results/table1_final/scenario_10/trajectory_scenario_10_mact_s1.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.681838,0.5741
0.251036,0.819304
-0.34661,0.799798
-0.679475,0.432333
-0.817111,0.0601728
-0.653225,-0.479527
-0.259103,-0.809444
0.191493,-0.86199
0.671287,-0.461593
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.718962,-0.516327 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at -0.195933,-0.840758 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.22368,-0.869075 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at 0.660146,-0.476896 size 0.03 fs empty border lc rgb 'black'
set object 11 circle at 0.847271,0.0444702 size 0.03 fs empty border lc rgb 'black'
set object 12 circle at 0.727964,0.502157 size 0.03 fs empty border lc rgb 'black'
set object 13 circle at 0.332725,0.793077 size 0.03 fs empty border lc rgb 'black'
set object 14 circle at -0.214941,0.836726 size 0.03 fs empty border lc rgb 'black'
set object 15 circle at -0.689864,0.411236 size 0.03 fs empty border lc rgb 'black'
set title 'mact_s2 (success, 501 steps, 0 coll.)'
plot for [i=0:9] 'docs/results/table1_final/scenario_10/trajectory_scenario_10_mact_s2.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.681838,0.5741
0.251036,0.819304
-0.34661,0.799798
-0.679475,0.432333
-0.817111,0.0601728
-0.653225,-0.479527
-0.259103,-0.809444
0.191493,-0.86199
0.671287,-0.461593
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.718962,-0.516327 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at -0.195933,-0.840758 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.22368,-0.869075 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at 0.660146,-0.476896 size 0.03 fs empty border lc rgb 'black'
set object 11 circle at 0.847271,0.0444702 size 0.03 fs empty border lc rgb 'black'
set object 12 circle at 0.727964,0.502157 size 0.03 fs empty border lc rgb 'black'
set object 13 circle at 0.332725,0.793077 size 0.03 fs empty border lc rgb 'black'
set object 14 circle at -0.214941,0.836726 size 0.03 fs empty border lc rgb 'black'
set object 15 circle at -0.689864,0.411236 size 0.03 fs empty border lc rgb 'black'
set title 'mact_s3 (success, 485 steps, 0 coll.)'
plot for [i=0:9] 'docs/results/table1_final/scenario_10/trajectory_scenario_10_mact_s3.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.681838,0.5741
0.251036,0.819304
-0.34661,0.799798
-0.679475,0.432333
-0.817111,0.0601728
-0.653225,-0.479527
-0.259103,-0.809444
0.191493,-0.86199
0.671287,-0.461593
e
unset multiplot

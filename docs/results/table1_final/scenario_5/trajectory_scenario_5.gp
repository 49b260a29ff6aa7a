set terminal pngcairo size 1680,1380 noenhanced font 'sans,10'
set output 'docs/results/table1_final/scenario_5/trajectory_scenario_5.png'
set datafile separator ','
set size ratio -1
unset key
set xrange [-1:1]
set yrange [-1:1]
set multiplot layout 3,4 rowsfirst title 'scenario_5, evaluation seed #0' font 'sans,13'
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.278163,-0.840313 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at 0.739062,-0.446152 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.757418,0.481291 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at -0.253757,0.773842 size 0.03 fs empty border lc rgb 'black'
set title 'apf (success, 530 steps, 0 coll.)'
plot for [i=0:4] 'docs/results/table1_final/scenario_5/trajectory_scenario_5_apf.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.214171,0.865231
-0.70163,0.491928
-0.653544,-0.576797
0.295587,-0.74915
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.278163,-0.840313 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at 0.739062,-0.446152 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.757418,0.481291 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at -0.253757,0.773842 size 0.03 fs empty border lc rgb 'black'
set title 'orca (success, 427 steps, 0 coll.)'
plot for [i=0:4] 'docs/results/table1_final/scenario_5/trajectory_scenario_5_orca.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.214171,0.865231
-0.70163,0.491928
-0.653544,-0.576797
0.295587,-0.74915
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.278163,-0.840313 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at 0.739062,-0.446152 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.757418,0.481291 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at -0.253757,0.773842 size 0.03 fs empty border lc rgb 'black'
set title 'ppo_s1 (success, 642 steps, 13 coll.)'
plot for [i=0:4] 'docs/results/table1_final/scenario_5/trajectory_scenario_5_ppo_s1.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.214171,0.865231
-0.70163,0.491928
-0.653544,-0.576797
0.295587,-0.74915
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.278163,-0.840313 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at 0.739062,-0.446152 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.757418,0.481291 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at -0.253757,0.773842 size 0.03 fs empty border lc rgb 'black'
set title 'ppo_s2 (success, 551 steps, 9 coll.)'
plot for [i=0:4] 'docs/results/table1_final/scenario_5/trajectory_scenario_5_ppo_s2.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.214171,0.865231
-0.70163,0.491928
-0.653544,-0.576797
0.295587,-0.74915
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.278163,-0.840313 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at 0.739062,-0.446152 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.757418,0.481291 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at -0.253757,0.773842 size 0.03 fs empty border lc rgb 'black'
set title 'ppo_s3 (success, 515 steps, 3 coll.)'
plot for [i=0:4] 'docs/results/table1_final/scenario_5/trajectory_scenario_5_ppo_s3.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.214171,0.865231
-0.70163,0.491928
-0.653544,-0.576797
0.295587,-0.74915
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.278163,-0.840313 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at 0.739062,-0.446152 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.757418,0.481291 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at -0.253757,0.773842 size 0.03 fs empty border lc rgb 'black'
set title 'sac_s1 (success, 481 steps, 0 coll.)'
plot for [i=0:4] 'docs/results/table1_final/scenario_5/trajectory_scenario_5_sac_s1.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.214171,0.865231
-0.70163,0.491928
-0.653544,-0.576797
0.295587,-0.74915
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.278163,-0.840313 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at 0.739062,-0.446152 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.757418,0.481291 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at -0.253757,0.773842 size 0.03 fs empty border lc rgb 'black'
set title 'sac_s2 (success, 470 steps, 0 coll.)'
plot for [i=0:4] 'docs/results/table1_final/scenario_5/trajectory_scenario_5_sac_s2.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.214171,0.865231
-0.70163,0.491928
-0.653544,-0.576797
0.295587,-0.74915
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.278163,-0.840313 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at 0.739062,-0.446152 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.757418,0.481291 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at -0.253757,0.773842 size 0.03 fs empty border lc rgb 'black'
set title 'sac_s3 (success, 470 steps, 0 coll.)'
plot for [i=0:4] 'docs/results/table1_final/scenario_5/trajectory_scenario_5_sac_s3.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.214171,0.865231
-0.70163,0.491928
-0.653544,-0.576797
0.295587,-0.74915
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.278163,-0.840313 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at 0.739062,-0.446152 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.757418,0.481291 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at -0.253757,0.773842 size 0.03 fs empty border lc rgb 'black'
set title 'mact_s1 (success, 480 steps, 0 coll.)'
plot for [i=0:4] 'docs/results/table1_final/scenario_5/trajectory_scenario_5_mact_s1.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.214171,0.865231
-0.70163,0.491928
-0.653544,-0.576797
0.295587,-0.74915
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.278163,-0.840313 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at 0.739062,-0.446152 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.757418,0.481291 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at -0.253757,0.773842 size 0.03 fs empty border lc rgb 'black'
set title 'mact_s2 (success, 468 steps, 0 coll.)'
plot for [i=0:4] 'docs/results/table1_final/scenario_5/trajectory_scenario_5_mact_s2.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.214171,0.865231
-0.70163,0.491928
-0.653544,-0.576797
0.295587,-0.74915
e
unset object
set object 1 circle at 0,0 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 2 circle at 0.45,0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 3 circle at -0.45,-0.2 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 4 circle at 0.2,-0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 5 circle at -0.2,0.45 size 0.1 fc rgb 'gray40' fs solid 0.6 border lc rgb 'black'
set object 6 circle at -0.881743,0.0638658 size 0.03 fs empty border lc rgb 'black'
set object 7 circle at -0.278163,-0.840313 size 0.03 fs empty border lc rgb 'black'
set object 8 circle at 0.739062,-0.446152 size 0.03 fs empty border lc rgb 'black'
set object 9 circle at 0.757418,0.481291 size 0.03 fs empty border lc rgb 'black'
set object 10 circle at -0.253757,0.773842 size 0.03 fs empty border lc rgb 'black'
set title 'mact_s3 (success, 475 steps, 0 coll.)'
plot for [i=0:4] 'docs/results/table1_final/scenario_5/trajectory_scenario_5_mact_s3.csv' every ::1 using (column(2+2*i)):(column(3+2*i)) with lines lw 2 lc (i+1), '-' using 1:2 with points pt 7 ps 0.8 lc rgb 'black'
0.83903,0.0072266
0.214171,0.865231
-0.70163,0.491928
-0.653544,-0.576797
0.295587,-0.74915
e
unset multiplot

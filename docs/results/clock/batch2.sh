#!/bin/bash
# side by side: one process seed 39, cluster seed 40, one process seed 40 (binaries of fe342b8 in /work/bin30)
D=/work/main/docs/results/clock
$D/inproc.sh 39
$D/readme.sh /work/bin30 b30 40
$D/inproc.sh 40

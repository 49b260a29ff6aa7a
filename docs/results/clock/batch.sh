#!/bin/bash
# The README's command on seeds 39-42, then one process on seed 39 (binaries of fe342b8 in /work/bin30)
D=/work/main/docs/results/clock
$D/readme.sh /work/bin30 b30 39 40 41 42
$D/inproc.sh 39

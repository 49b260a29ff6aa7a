#!/bin/bash
/work/runs/s23/readme.sh /work/bin30 b30 39 40 41 42
cd /work/main
t0=$(date +%s.%N)
/work/bin30/learner/mact_train -c deploy/configs/train_10.yaml -s 39 -o /work/runs/s23/readme/inproc_s39 > /work/runs/s23/readme/inproc_s39.log 2>&1
t1=$(date +%s.%N)
echo "inproc seed 39 wall $(echo "$t1 - $t0" | bc) s $(date +%H:%M)" >> /work/runs/s23/readme/times.txt

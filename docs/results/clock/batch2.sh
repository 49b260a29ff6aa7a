#!/bin/bash
# side by side: one process seed 39, cluster seed 40, one process seed 40 (binaries of fe342b8 in /work/bin30)
cd /work/main
inproc() {
  t0=$(date +%s.%N)
  /work/bin30/learner/mact_train -c deploy/configs/train_10.yaml -s $1 -o /work/runs/s23/readme/inproc_s$1 > /work/runs/s23/readme/inproc_s$1.log 2>&1
  t1=$(date +%s.%N)
  echo "inproc seed $1 wall $(echo "$t1 - $t0" | bc) s $(date +%H:%M)" >> /work/runs/s23/readme/times.txt
}
inproc 39
/work/runs/s23/readme.sh /work/bin30 b30 40
inproc 40

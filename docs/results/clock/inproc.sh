#!/bin/bash
# inproc.sh SEED... : one process (mact_train -c deploy/configs/train_10.yaml, fe342b8's binaries in
# /work/bin30), one seed after another, into /work/runs/s23/readme/inproc_sSEED; appends
# "inproc seed SEED wall W s HH:MM" to /work/runs/s23/readme/times.txt
cd /work/main
for s in "$@"; do
  t0=$(date +%s.%N)
  /work/bin30/learner/mact_train -c deploy/configs/train_10.yaml -s $s -o /work/runs/s23/readme/inproc_s$s > /work/runs/s23/readme/inproc_s$s.log 2>&1
  t1=$(date +%s.%N)
  echo "inproc seed $s wall $(echo "$t1 - $t0" | bc) s $(date +%H:%M)" >> /work/runs/s23/readme/times.txt
done

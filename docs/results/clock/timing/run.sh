#!/bin/bash
# usage: run.sh SEED MODE...  (stage-1 timing runs of 100k env steps, one after another)
cd /work/main
B=${BIN:-/work/bin24/bin}
S=$1; shift
for m in "$@"; do
  OUT=/work/runs/s21/timing/cl_${m}${TAG}_s$S
  t0=$(date +%s.%N)
  unshare -n sh -c "ip link set lo up && exec $B/deploy/tools/mact_launch -c /work/runs/s21/timing/cluster_$m.yaml --bin-dir $B -s $S -o $OUT" > $OUT.launch.log 2>&1
  t1=$(date +%s.%N)
  bash deploy/shm_clean.sh > /dev/null 2>&1
  echo "$m$TAG seed $S wall $(echo "$t1 - $t0" | bc) s; $(grep -o 'learner: done.*' $OUT/logs/learner.log 2>/dev/null | grep -oE 'policy version [0-9]+, [0-9.]+ s')" >> /work/runs/s21/timing/times.txt
done

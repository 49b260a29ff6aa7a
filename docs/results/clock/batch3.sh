#!/bin/bash
cd /work/main
for s in 39 40; do
  OUT=/work/runs/s23/readme/one_s$s
  t0=$(date +%s.%N)
  unshare -n sh -c "ip link set lo up && exec /work/bin30/deploy/tools/mact_launch -c deploy/configs/experiments/cluster_10_one_actor.yaml --bin-dir /work/bin30 -s $s -o $OUT" > $OUT.launch.log 2>&1
  t1=$(date +%s.%N)
  bash deploy/shm_clean.sh > /dev/null 2>&1
  echo "one_actor seed $s wall $(echo "$t1 - $t0" | bc) s $(date +%H:%M)" >> /work/runs/s23/readme/times.txt
done

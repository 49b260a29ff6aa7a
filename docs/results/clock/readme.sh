#!/bin/bash
# readme.sh BIN TAG SEED... : the README's command (cluster_10.yaml, or the cluster config in
# $CONFIG) with binaries BIN, one seed after another, into /work/runs/s23/readme/TAG_sSEED
B=$1; T=$2; shift 2
C=${CONFIG:-deploy/configs/cluster_10.yaml}
cd /work/main
for s in "$@"; do
  OUT=/work/runs/s23/readme/${T}_s$s
  t0=$(date +%s.%N)
  unshare -n sh -c "ip link set lo up && exec $B/deploy/tools/mact_launch -c $C --bin-dir $B -s $s -o $OUT" > $OUT.launch.log 2>&1
  t1=$(date +%s.%N)
  bash deploy/shm_clean.sh > /dev/null 2>&1
  echo "$T seed $s wall $(echo "$t1 - $t0" | bc) s $(date +%H:%M)" >> /work/runs/s23/readme/times.txt
done

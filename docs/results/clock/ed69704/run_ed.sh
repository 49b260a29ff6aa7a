#!/bin/bash
# run_ed.sh SEED...: section 32's clocked cluster with ed69704's binaries (/work/bin21/bin)
cd /work/main
for s in "$@"; do
  OUT=/work/runs/s24/ed/ed_s$s
  t0=$(date +%s.%N)
  unshare -n sh -c "ip link set lo up && exec /work/bin21/bin/deploy/tools/mact_launch -c /work/runs/s24/ed/cluster_ed.yaml --bin-dir /work/bin21/bin -s $s -o $OUT" > $OUT.launch.log 2>&1
  t1=$(date +%s.%N)
  bash deploy/shm_clean.sh > /dev/null 2>&1
  echo "ed seed $s wall $(echo "$t1 - $t0" | bc) s $(date +%H:%M)" >> /work/runs/s24/ed/times.txt
  /work/bin30/actor/mact_evaluate --policy mact=$OUT/policy.bin --scenario deploy/configs/scenario_10.yaml --episodes 50 --out $OUT/eval50 > $OUT.eval.log 2>&1
done

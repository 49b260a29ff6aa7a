#!/bin/bash
# one.sh SEED... : one process (build/learner/mact_train -c deploy/configs/train_10.yaml) per seed,
# into /work/runs/s27/one_sSEED, then 50 evaluation episodes; times in /work/runs/s27/times.txt
cd /work/main
for s in "$@"; do
  OUT=/work/runs/s27/one_s$s
  t0=$(date +%s.%N)
  build/learner/mact_train -c deploy/configs/train_10.yaml -s $s -o $OUT > $OUT.log 2>&1
  t1=$(date +%s.%N)
  echo "one seed $s wall $(echo "$t1 - $t0" | bc) s $(date +%H:%M)" >> /work/runs/s27/times.txt
  build/actor/mact_evaluate --policy mact=$OUT/policy.bin --scenario deploy/configs/scenario_10.yaml \
    --episodes 50 --out $OUT/eval50 > $OUT.eval.log 2>&1
done

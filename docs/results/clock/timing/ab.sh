#!/bin/bash
# ab.sh SEED... : first-stage timing, new (bin30) then old (bin29), per seed
for s in "$@"; do
  BIN=/work/bin30 TAG=_b30 bash /work/runs/s21/timing/run.sh $s idle
  BIN=/work/bin29 TAG=_b29 bash /work/runs/s21/timing/run.sh $s idle
done

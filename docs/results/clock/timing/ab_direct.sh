#!/bin/bash
# first-stage A/B/C: bin30 (ofstream in the loop), bin32 (DirectFile past the cache, in the loop), bin33 (DirectFile in a forked child)
cd /work/runs/s21/timing
for s in 2 3; do
  BIN=/work/bin30 TAG=_b30abc ./run.sh $s idle
  BIN=/work/bin32 TAG=_b32direct ./run.sh $s idle
  BIN=/work/bin33 TAG=_b33forkdirect ./run.sh $s idle
done

#!/bin/bash
# first-stage A/B: bin30 (checkpoint in the loop) vs bin31 (checkpoint by a forked child), alternating
cd /work/runs/s21/timing
for s in 2 3; do
  BIN=/work/bin30 TAG=_b30ab S=$s ./run.sh $s idle
  BIN=/work/bin31 TAG=_b31fork ./run.sh $s idle
done

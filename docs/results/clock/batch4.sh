#!/bin/bash
# batch4.sh SEED... : one actor of 4 arenas (experiments/cluster_10_one_actor.yaml) on
# seeds of RESULTS 32 (where the free-running cluster had missed at least once;
# the clocked two-actor cluster 8/8 inside), one after another, each evaluated
# on 50 episodes right after its run. Run as: batch4.sh 1 2 (05:42), then
# batch4.sh 4 29 30 31 35 (06:55).
CONFIG=deploy/configs/experiments/cluster_10_one_actor.yaml EVAL=1 /work/main/docs/results/clock/readme.sh /work/bin30 one "$@"

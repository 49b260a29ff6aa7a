#!/bin/bash
# As it ran here (paths under /work/runs; the source runs are docs/results/clock/readme_s1, readme_s30, ed69704_s30, one_s*, inproc_s39/40, their starts in starts/).
# One process's second stage from a cluster run's first stage (RESULTS 29's crossing, for the clocked cluster).
# usage: run.sh SRC_RUN_DIR SEED TAG
set -u
SRC=$1; SEED=$2; TAG=$3
BIN=/work/bin30
OUT=/work/runs/s25/cross/$TAG
mkdir -p $OUT/0_stage1
cp $SRC/0_stage1/checkpoint.bin $SRC/0_stage1/config.yaml $SRC/0_stage1/curve.csv $SRC/0_stage1/selection.csv $OUT/0_stage1/
cd /work/main
start=$(date +%s.%N)
$BIN/learner/mact_train -c deploy/configs/train_10.yaml -s $SEED -o $OUT --from-stage stage2 > $OUT/train.log 2>&1
end=$(date +%s.%N)
$BIN/actor/mact_evaluate --policy mact=$OUT/policy.bin --scenario deploy/configs/scenario_10.yaml --episodes 50 --out $OUT/eval50 > $OUT/eval.log 2>&1
echo "$TAG seed $SEED wall $(echo "$end - $start" | bc) s $(date +%H:%M) $(grep '| mact |' $OUT/eval50/results.md | cut -d'|' -f6,7)" >> /work/runs/s25/cross/times.txt

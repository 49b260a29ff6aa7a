#!/bin/bash
# probe.sh CONFIG TAG SRC_RUN SEED: one process's second stage (CONFIG, --from-stage stage2) from
# SRC_RUN's first stage, then 50 evaluation episodes; "TAG seed SEED ... success | danger val ..." to
# $OUTROOT/times.txt (default /work/runs/s26/probe). Binaries in $BIN (default /work/bin30).
set -u
C=$1; TAG=$2; SRC=$3; SEED=$4
BIN=${BIN:-/work/bin30}; R=${OUTROOT:-/work/runs/s26/probe}
OUT=$R/$TAG
mkdir -p $OUT/0_stage1
cp $SRC/0_stage1/checkpoint.bin $SRC/0_stage1/config.yaml $SRC/0_stage1/curve.csv $SRC/0_stage1/selection.csv $OUT/0_stage1/
cd /work/main
start=$(date +%s.%N)
$BIN/learner/mact_train -c $C -s $SEED -o $OUT --from-stage stage2 > $OUT/train.log 2>&1
end=$(date +%s.%N)
$BIN/actor/mact_evaluate --policy mact=$OUT/policy.bin --scenario deploy/configs/scenario_10.yaml --episodes 50 --out $OUT/eval50 > $OUT/eval.log 2>&1
echo "$TAG seed $SEED wall $(echo "$end - $start" | bc) s $(date +%H:%M) $(grep '| mact |' $OUT/eval50/results.md | cut -d'|' -f6,7) val $(cut -d, -f4 $OUT/1_stage2/selection.csv | tail -n +2 | tr '\n' ' ')" >> $R/times.txt

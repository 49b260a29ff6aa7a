#!/bin/bash
# As it ran here (paths under /work/runs; the source runs are docs/results/clock/readme_s1, readme_s30, ed69704_s30, one_s*, inproc_s39/40, their starts in starts/).
# The cluster's second stage from a first stage on disk (RESULTS 29's --from-stage), timed, in a namespace.
# usage: run.sh SRC_RUN_DIR SEED TAG [CLUSTER_CONFIG] [BIN]
set -u
SRC=$1; SEED=$2; TAG=$3; CONFIG=${4:-deploy/configs/cluster_10.yaml}; BIN=${5:-/work/bin30}
OUT=/work/runs/s25/c2/$TAG
mkdir -p $OUT/0_stage1
cp $SRC/0_stage1/checkpoint.bin $SRC/0_stage1/config.yaml $SRC/0_stage1/curve.csv $SRC/0_stage1/selection.csv $OUT/0_stage1/
cd /work/main
start=$(date +%s.%N)
unshare -n sh -c "ip link set lo up && exec $BIN/deploy/tools/mact_launch -c $CONFIG --bin-dir $BIN -s $SEED -o $OUT --from-stage stage2" > $OUT/launch.out 2>&1
end=$(date +%s.%N)
bash deploy/shm_clean.sh > /dev/null 2>&1
$BIN/actor/mact_evaluate --policy mact=$OUT/policy.bin --scenario deploy/configs/scenario_10.yaml --episodes 50 --out $OUT/eval50 > $OUT/eval.log 2>&1
echo "$TAG seed $SEED wall $(echo "$end - $start" | bc) s $(date +%H:%M) $(grep '| mact |' $OUT/eval50/results.md | cut -d'|' -f6,7) val $(cut -d, -f4 $OUT/1_stage2/selection.csv | tail -n +2 | tr '\n' ' ')" >> /work/runs/s25/c2/times.txt

#!/bin/bash
# stage2.sh MODE SRC_RUN_DIR SEED TAG: a second stage from a first stage on disk (a copy of
# SRC_RUN_DIR/0_stage1/ with its checkpoint.bin; RESULTS 29's --from-stage), timed, then its
# policy.bin on 50 episodes of scenario_10.yaml into eval50/. MODE one: one process (mact_train -c
# $CONFIG, default deploy/configs/train_10.yaml; RESULTS 38's probes: an overlay of it); MODE
# cluster: the README's cluster ($CONFIG, default deploy/configs/cluster_10.yaml) in a network
# namespace of its own. Binaries in $BIN (default
# /work/bin30, fe342b8's), output in $OUTROOT/TAG (default /work/runs/s25/<cross|c2>, as it ran);
# appends "TAG seed SEED wall W s HH:MM success | danger val V..." to $OUTROOT/times.txt.
# RESULTS 37's runs: starts from docs/results/clock/readme_s1, readme_s30, ed69704_s30, one_s*,
# inproc_s39/40 (their first stages in starts/; the runs' folders then held the checkpoints).
set -u
MODE=$1; SRC=$2; SEED=$3; TAG=$4
BIN=${BIN:-/work/bin30}
case $MODE in
  one) R=${OUTROOT:-/work/runs/s25/cross} ;;
  cluster) R=${OUTROOT:-/work/runs/s25/c2} ;;
  *) echo "stage2.sh: MODE must be one or cluster, not '$MODE'" >&2; exit 2 ;;
esac
OUT=$R/$TAG
mkdir -p $OUT/0_stage1
cp $SRC/0_stage1/checkpoint.bin $SRC/0_stage1/config.yaml $SRC/0_stage1/curve.csv $SRC/0_stage1/selection.csv $OUT/0_stage1/
cd /work/main
start=$(date +%s.%N)
if [ $MODE = one ]; then
  $BIN/learner/mact_train -c ${CONFIG:-deploy/configs/train_10.yaml} -s $SEED -o $OUT --from-stage stage2 > $OUT/train.log 2>&1
else
  unshare -n sh -c "ip link set lo up && exec $BIN/deploy/tools/mact_launch -c ${CONFIG:-deploy/configs/cluster_10.yaml} --bin-dir $BIN -s $SEED -o $OUT --from-stage stage2" > $OUT/launch.out 2>&1
fi
end=$(date +%s.%N)
[ $MODE = cluster ] && bash deploy/shm_clean.sh > /dev/null 2>&1
$BIN/actor/mact_evaluate --policy mact=$OUT/policy.bin --scenario deploy/configs/scenario_10.yaml --episodes 50 --out $OUT/eval50 > $OUT/eval.log 2>&1
echo "$TAG seed $SEED wall $(echo "$end - $start" | bc) s $(date +%H:%M) $(grep '| mact |' $OUT/eval50/results.md | cut -d'|' -f6,7) val $(cut -d, -f4 $OUT/1_stage2/selection.csv | tail -n +2 | tr '\n' ' ')" >> $R/times.txt

#!/bin/bash
# usage: cool.sh SRC_RUN SEED  (cluster, stages cool + stage2 from SRC_RUN's stage-1 end)
cd /work/snap16
src=$1; s=$2; out=/work/runs/s17/cool_s$s; rm -rf $out; mkdir -p $out/0_stage1
cp $src/0_stage1/{checkpoint.bin,curve.csv,selection.csv,policy.bin,config.yaml} $out/0_stage1/
start=$(date +%s)
unshare -n sh -c "ip link set lo up && exec bin/deploy/tools/mact_launch -c probe/cluster_10_cool.yaml -s $s -o $out --bin-dir bin --from-stage cool" > $out.log 2>&1
fastdds shm clean >/dev/null 2>&1
wall=$(( $(date +%s) - start ))
bin/actor/mact_evaluate --policy mact=$out/policy.bin --scenario deploy/configs/scenario_10.yaml --episodes 50 --out $out/eval_policy > /dev/null 2>&1
bin/actor/mact_evaluate --policy mact=$out/policy_last.bin --scenario deploy/configs/scenario_10.yaml --episodes 50 --out $out/eval_policy_last > /dev/null 2>&1
echo "cool s$s done $(date +%T) wall ${wall}s cool-end $(tail -1 $out/1_cool/selection.csv | cut -d, -f4,5): $(grep -h 'mact' $out/eval_policy/results.md | tail -1 | cut -d'|' -f6,7)" >> /work/runs/s17/progress.txt

#!/bin/bash
# usage: stage2.sh KIND CONFIG NAME SRC_RUN SEED   (in /work/snap16)
# KIND cluster: mact_launch -c CONFIG --from-stage stage2; KIND inproc: mact_train -c CONFIG --from-stage stage2
# from SRC_RUN's stage-1 checkpoint; results in /work/runs/s17/NAME_sSEED, line in /work/runs/s17/progress.txt
while [ -e /work/runs/s17/pause ]; do sleep 5; done
cd /work/snap16
kind=$1; cfg=$2; name=$3; src=$4; s=$5; ckpt=${6:-checkpoint.bin}
out=/work/runs/s17/${name}_s$s; rm -rf $out; mkdir -p $out/0_stage1
cp $src/0_stage1/{curve.csv,selection.csv,policy.bin,config.yaml} $out/0_stage1/ && cp $src/0_stage1/$ckpt $out/0_stage1/checkpoint.bin
start=$(date +%s)
if [ $kind = cluster ]; then
  unshare -n sh -c "ip link set lo up && exec bin/deploy/tools/mact_launch -c $cfg -s $s -o $out --bin-dir bin --from-stage stage2" > $out.log 2>&1
  fastdds shm clean >/dev/null 2>&1
else
  bin/learner/mact_train -c $cfg -s $s -o $out --from-stage stage2 > $out.log 2>&1
fi
wall=$(( $(date +%s) - start ))
bin/actor/mact_evaluate --policy mact=$out/policy.bin --scenario deploy/configs/scenario_10.yaml --episodes 50 --out $out/eval_policy > /dev/null 2>&1
bin/actor/mact_evaluate --policy mact=$out/policy_last.bin --scenario deploy/configs/scenario_10.yaml --episodes 50 --out $out/eval_policy_last > /dev/null 2>&1
b50=$(awk -F, 'NR==7{print $11}' $out/1_stage2/curve.csv)
echo "$name s$s done $(date +%T) wall ${wall}s beta50k $b50: $(grep -h 'mact' $out/eval_policy/results.md | tail -1 | cut -d'|' -f6,7)" >> /work/runs/s17/progress.txt

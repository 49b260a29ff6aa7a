#!/bin/bash
# collect.sh: copies RESULTS 39's runs into this folder (configs, curves, selections, logs, the
# 50-episode tables; the README's runs' policy.bin; one process's runs are deterministic: no
# policy kept). Sources: /work/runs/s27/readme/free39_sSEED (the README's command, readme.sh)
# and /work/runs/s27/one_sSEED (mact_train, one.sh).
here=$(cd $(dirname $0) && pwd)
for src in /work/runs/s27/readme/free39_s* /work/runs/s27/one_s*; do
  [ -d $src ] || continue
  name=$(basename $src)
  case $name in free39_*) name=readme_${name#free39_} ;; esac
  dst=$here/$name
  mkdir -p $dst/eval50
  cp $src/curve.csv $dst/
  for st in 0_stage1 1_stage2; do
    mkdir -p $dst/$st
    cp $src/$st/config.yaml $src/$st/curve.csv $src/$st/selection.csv $dst/$st/
    [ -d $src/$st/logs ] && cp -r $src/$st/logs $dst/$st/
  done
  cp $src/eval50/results.md $src/eval50/results.csv $dst/eval50/
  [ -f $src.launch.log ] && cp $src.launch.log $dst/launch.log
  [ -f $src.log ] && cp $src.log $dst/train.log
  case $name in readme_*) cp $src/policy.bin $dst/ ;; esac
done
cp /work/runs/s27/times.txt $here/times_one.txt
cp /work/runs/s27/readme/times.txt $here/times_readme.txt
cp /work/runs/s27/one.sh $here/

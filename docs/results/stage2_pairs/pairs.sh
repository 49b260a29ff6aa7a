#!/bin/bash
# pairs.sh LIST: one process's second stage (mact_train --from-stage stage2, the run's own seed)
# from the first stage of each cluster run in LIST (lines "TAG SRC_RUN_DIR SEED"), two at a time
# (one per core), through ../stage2_draws/stage2.sh one; results in $OUTROOT/times.txt (default
# /work/runs/s26/pairs). RESULTS 38: every start of a run of the README's cluster still on disk,
# so each cluster second stage has one process's deterministic second stage from the same start.
set -u
LIST=$1
export OUTROOT=${OUTROOT:-/work/runs/s26/pairs}
mkdir -p $OUTROOT
here=$(cd $(dirname $0) && pwd)
while read -r tag src seed; do
  [ -z "$tag" ] && continue
  while [ $(jobs -rp | wc -l) -ge 2 ]; do sleep 5; done
  bash $here/../stage2_draws/stage2.sh one $src $seed $tag &
  sleep 2
done < $LIST
wait

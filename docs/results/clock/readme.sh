#!/bin/bash
# readme.sh BIN TAG SEED... : the README's command (cluster_10.yaml, or the cluster config in
# $CONFIG) with the binaries in BIN, one seed after another, each in a network namespace of its
# own, into $OUTROOT/$PREFIX${TAG}_sSEED (OUTROOT default /work/runs/s23/readme, PREFIX empty);
# appends "TAG seed SEED wall W s HH:MM" to $OUTROOT/times.txt, with "; policy version V, T s"
# from the learner's last line where the run has one stage. EVAL=1: each run's policy.bin then
# goes through 50 episodes of scenario_10.yaml ($EVAL_BIN's mact_evaluate, default BIN's) into
# its eval50/. The other scripts here (batch*.sh, timing/run.sh, ed69704/run_ed.sh) call this.
B=$1; T=$2; shift 2
C=${CONFIG:-deploy/configs/cluster_10.yaml}
R=${OUTROOT:-/work/runs/s23/readme}
cd /work/main
for s in "$@"; do
  OUT=$R/${PREFIX}${T}_s$s
  t0=$(date +%s.%N)
  unshare -n sh -c "ip link set lo up && exec $B/deploy/tools/mact_launch -c $C --bin-dir $B -s $s -o $OUT" > $OUT.launch.log 2>&1
  t1=$(date +%s.%N)
  bash deploy/shm_clean.sh > /dev/null 2>&1
  done_line=$(grep -o 'learner: done.*' $OUT/logs/learner.log 2>/dev/null | grep -oE 'policy version [0-9]+, [0-9.]+ s')
  echo "$T seed $s wall $(echo "$t1 - $t0" | bc) s $(date +%H:%M)${done_line:+; $done_line}" >> $R/times.txt
  if [ -n "$EVAL" ]; then
    ${EVAL_BIN:-$B}/actor/mact_evaluate --policy mact=$OUT/policy.bin --scenario deploy/configs/scenario_10.yaml \
      --episodes 50 --out $OUT/eval50 > $OUT.eval.log 2>&1
  fi
done

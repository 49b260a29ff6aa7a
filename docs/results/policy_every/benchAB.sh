#!/bin/bash
# usage (from the repository root): RUNDIR=runs/ab docs/results/policy_every/benchAB.sh NAME CONFIG BINDIR
# 60k env steps of CONFIG (p50_60k.yaml or p10_60k.yaml; they read
# RUNDIR/p50_train.yaml or RUNDIR/p10_train.yaml: copy them there and replace
# RUNDIR inside with that folder), children from BINDIR; appends one line to stdout.
RUNDIR=${RUNDIR:-runs/ab}
name=$1; cfg=$2; bin=$3
mkdir -p "$RUNDIR"; rm -rf "$RUNDIR/$name"
unshare -n sh -c "ip link set lo up && exec build/deploy/tools/mact_launch -c $cfg -o $RUNDIR/$name --domain 9 --bin-dir $bin" > "$RUNDIR/$name.log" 2>&1
fastdds shm clean >/dev/null 2>&1
L=$RUNDIR/$name/logs/learner.log
echo "$name: $(grep -h 'done:' $L | grep -o '[0-9]* updates, [0-9]* chunks' | head -1); $(grep -h 'done:' $L | grep -o 'policy version [0-9]*, [0-9]* s'); $(grep -h 'done:' $L | grep -o 'policy lag [0-9.]* versions'); $(grep -h 'done:' $L | grep -o 'staging peak [0-9]*'); swaps $(grep -h 'publish -> applied' $RUNDIR/$name/logs/actor_*.log | grep -o 'p99 [0-9.]* ms' | tr '\n' ' ')"

#!/bin/bash
# usage (from the repository root): RUNDIR=runs/pace docs/results/pace/benchAB.sh NAME CONFIG BINDIR
# 60k env steps of CONFIG (base_60k.yaml or pace_60k.yaml; they read
# RUNDIR/base_train.yaml or RUNDIR/pace_train.yaml: copy them there and replace
# RUNDIR inside with that folder), children from BINDIR; appends one line to stdout.
RUNDIR=${RUNDIR:-runs/pace}
name=$1; cfg=$2; bin=$3
mkdir -p "$RUNDIR"; rm -rf "$RUNDIR/$name"
unshare -n sh -c "ip link set lo up && exec build/deploy/tools/mact_launch -c $cfg -o $RUNDIR/$name --domain 9 --bin-dir $bin" > "$RUNDIR/$name.log" 2>&1
fastdds shm clean >/dev/null 2>&1
L=$RUNDIR/$name/logs/learner.log
echo "$name: $(grep -h 'done:' $L | grep -o 'policy version [0-9]*, [0-9]* s'); $(grep -h 'done:' $L | grep -o 'policy lag [0-9.]* versions (mean, [0-9]* updates)'); $(grep -h 'done:' $L | grep -o 'staging peak [0-9]* chunks (high-water mark [0-9]*), [0-9]* on the mean at an ingest'); $(grep -h 'stopped after' $RUNDIR/$name/logs/actor_*.log | grep -o 'waited [0-9.]* s[^,]*' | tr '\n' ' ') swaps $(grep -h 'publish -> applied' $RUNDIR/$name/logs/actor_*.log | grep -o 'p99 [0-9.]* ms' | tr '\n' ' ')"

#!/bin/bash
# usage: benchAB.sh NAME CONFIG BINDIR -- 60k env steps of cluster_10_reference overlays, in /work/main
cd /work/main
name=$1; cfg=$2; bin=$3
rm -rf /work/runs/s14/ab/$name; mkdir -p /work/runs/s14/ab
unshare -n sh -c "ip link set lo up && exec build/deploy/tools/mact_launch -c $cfg -o /work/runs/s14/ab/$name --domain 9 --bin-dir $bin" > /work/runs/s14/ab/$name.log 2>&1
fastdds shm clean >/dev/null 2>&1
L=/work/runs/s14/ab/$name/logs/learner.log
echo "$name: $(grep -h 'done:' $L | grep -o '[0-9]* updates, [0-9]* chunks' | head -1); $(grep -h 'done:' $L | grep -o 'policy version [0-9]*, [0-9]* s'); last progress lag: $(grep -h 'env steps (' $L | tail -1 | grep -o 'lag [0-9.]*\( (mean [0-9.]*)\)\?'); $(grep -h 'done:' $L | grep -o 'staging peak [0-9]*'); swaps $(grep -h 'publish -> applied' /work/runs/s14/ab/$name/logs/actor_*.log | grep -o 'p99 [0-9.]* ms' | tr '\n' ' ')"

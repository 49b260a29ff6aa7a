#!/bin/bash
# usage: benchAB.sh NAME CONFIG BINDIR -- 60k env steps, run in /work/main
cd /work/main
name=$1; cfg=$2; bin=$3
rm -rf /work/runs/s15/ab/$name
unshare -n sh -c "ip link set lo up && exec build/deploy/tools/mact_launch -c $cfg -o /work/runs/s15/ab/$name --domain 9 --bin-dir $bin" > /work/runs/s15/ab/$name.log 2>&1
fastdds shm clean >/dev/null 2>&1
L=/work/runs/s15/ab/$name/logs/learner.log
echo "$name: $(grep -h 'done:' $L | grep -o '[0-9]* updates, [0-9]* chunks' | head -1); $(grep -h 'done:' $L | grep -o 'policy version [0-9]*, [0-9]* s'); $(grep -h 'done:' $L | grep -o 'policy lag [0-9.]* versions'); $(grep -h 'done:' $L | grep -o 'staging peak [0-9]*'); swaps $(grep -h 'publish -> applied' /work/runs/s15/ab/$name/logs/actor_*.log | grep -o 'p99 [0-9.]* ms' | tr '\n' ' ')"

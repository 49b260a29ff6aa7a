#!/bin/bash
# usage: bench60k.sh NAME CONFIG [idle]   -- 60k env steps of cluster_10_reference (swap.yaml overlays), in /work/main
cd /work/main
name=$1; cfg=$2; mode=$3
rm -rf /work/runs/s14/$name
unshare -n sh -c "ip link set lo up && exec build/deploy/tools/mact_launch -c $cfg -o /work/runs/s14/$name --domain 9" > /work/runs/s14/$name.log 2>&1
fastdds shm clean >/dev/null 2>&1
echo "$name: $(grep -h 'done:' /work/runs/s14/$name/logs/learner.log | grep -o '[0-9]* updates, [0-9]* chunks' | head -1); $(grep -h 'done:' /work/runs/s14/$name/logs/learner.log | grep -o 'policy version [0-9]*, [0-9]* s'); $(grep -h 'publish -> applied' /work/runs/s14/$name/logs/actor_*.log | grep -o 'p50.*' | tr '\n' ';'); disc steps $(grep -o 'stopped after [0-9]* steps' /work/runs/s14/$name/logs/discriminator.log)"

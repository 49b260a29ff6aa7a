#!/bin/bash
# affa.sh SEED MASK TAG : first-stage timing (bin30) with both actors' threads set to CPU mask MASK after their start
S=$1; M=$2; T=$3
( for i in $(seq 1 100); do A=$(pgrep -f "bin30/actor/mact_actor" | tr '\n' ' '); [ $(echo $A | wc -w) -ge 2 ] && break; sleep 0.1; done
  sleep 2; for a in $A; do taskset -a -p $M $a > /dev/null; done
  echo "actors $A mask $M: $(for a in $A; do taskset -p $a; done)" >> /work/runs/s23/aff.log ) &
BIN=/work/bin30 TAG=_b30_$T bash /work/runs/s21/timing/run.sh $S idle

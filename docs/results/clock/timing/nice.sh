#!/bin/bash
# nice.sh SEED NICE : first-stage timing (bin30) with the discriminator's threads reniced to NICE after its start
S=$1; N=$2
( for i in $(seq 1 100); do D=$(pgrep -f "bin30/discriminator/mact_discriminator"); [ -n "$D" ] && break; sleep 0.1; done
  sleep 2; for t in /proc/$D/task/*; do renice -n $N -p ${t##*/} > /dev/null; done
  echo "reniced $D to $N: $(ls /proc/$D/task | wc -l) threads" >> /work/runs/s23/nice.log ) &
BIN=/work/bin30 TAG=_b30_nice$N bash /work/runs/s21/timing/run.sh $S idle

#!/bin/bash
# aff.sh SEED MASK [BINTAG] : first-stage timing (bin31) with the discriminator's threads set to CPU mask MASK after its start
S=$1; M=$2; B=${3:-31}
( for i in $(seq 1 100); do D=$(pgrep -f "bin$B/discriminator/mact_discriminator"); [ -n "$D" ] && break; sleep 0.1; done
  sleep 2; taskset -a -p $M $D > /dev/null
  echo "disc $D mask $M: $(taskset -p $D)" >> /work/runs/s23/aff.log ) &
BIN=/work/bin$B TAG=_b${B}_disc$M bash /work/runs/s21/timing/run.sh $S idle

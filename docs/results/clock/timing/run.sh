#!/bin/bash
# usage: run.sh SEED MODE...  (stage-1 timing runs of 100k env steps, one after another,
# cluster_MODE.yaml with the binaries in $BIN, into cl_MODE${TAG}_sSEED; ../readme.sh runs each)
S=$1; shift
for m in "$@"; do
  CONFIG=/work/runs/s21/timing/cluster_$m.yaml OUTROOT=/work/runs/s21/timing PREFIX=cl_ \
    /work/main/docs/results/clock/readme.sh "${BIN:-/work/bin24/bin}" "$m$TAG" "$S"
done

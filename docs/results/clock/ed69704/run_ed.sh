#!/bin/bash
# run_ed.sh SEED...: section 32's clocked cluster with ed69704's binaries (/work/bin21/bin), each
# run evaluated with fe342b8's mact_evaluate (today's scenario_10.yaml has a key ed69704 does not read)
CONFIG=/work/runs/s24/ed/cluster_ed.yaml OUTROOT=/work/runs/s24/ed EVAL=1 EVAL_BIN=/work/bin30 \
  /work/main/docs/results/clock/readme.sh /work/bin21/bin ed "$@"

#!/bin/bash
# batch5.sh SEED... : the README's command (two actors of 2 arenas, cluster_10.yaml) with the
# binaries of fe342b8 on seeds where one actor of 4 arenas missed (batch4.sh), each evaluated on
# 50 episodes right after its run: are these seeds still inside with two actors (RESULTS 32
# passed them with ed69704's binaries)?
EVAL=1 /work/main/docs/results/clock/readme.sh /work/bin30 b30 "$@"

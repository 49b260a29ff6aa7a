#!/bin/bash
# One actor of 4 arenas, seeds 39 and 40 (times.txt's "one_actor" lines; this
# script's readme.sh writes the tag, "one").
CONFIG=deploy/configs/experiments/cluster_10_one_actor.yaml "$(dirname "$0")/readme.sh" /work/bin30 one 39 40

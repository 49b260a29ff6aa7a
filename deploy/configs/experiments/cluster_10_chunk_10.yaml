# Experiment (docs/RESULTS.md section 20): the README's local cluster
# (cluster_10.yaml) with 10-step transition chunks instead of its recipe's (50 in section 20,
# 1 since section 27):
# each agent's steps reach the learner sooner (one process hands over every
# step at once; chunks of 200 learned worse, docs/BENCHMARKS.md).
#   build/deploy/tools/mact_launch -c deploy/configs/experiments/cluster_10_chunk_10.yaml -s 1 \
#     -o runs/experiments/cluster_10_chunk_10_s1
base: deploy/configs/cluster_10.yaml
output_dir: runs/experiments/cluster_10_chunk_10
actors: {extra_args: [--arenas, '2', --chunk-length, '10']}   # EXPERIMENT: --chunk-length 10

# Experiment (docs/BENCHMARKS.md, "Transitions delivered"): the README's local
# cluster (cluster_10.yaml: the default recipe, learner, discriminator, 2
# actors x 2 arenas) with 200-step transition chunks instead of its recipe's (50 then, 1 since
# RESULTS section 27):
# does the recipe learn the same when each agent's steps reach the learner in
# larger, later batches?
#   build/deploy/tools/mact_launch -c deploy/configs/experiments/cluster_10_chunk_200.yaml -o runs/cluster_chunk_200_s1
base: deploy/configs/cluster_10.yaml
output_dir: runs/experiments/cluster_10_chunk_200
actors: {extra_args: [--arenas, '2', --chunk-length, '200']}   # EXPERIMENT: --chunk-length 200

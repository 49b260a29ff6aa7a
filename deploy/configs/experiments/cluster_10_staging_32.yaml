# Experiment (docs/RESULTS.md section 19): the README's local cluster
# (cluster_10.yaml) reading experiments/train_10_staging_32.yaml (the learner
# pauses the actors at 32 staged chunks instead of 256).
#   build/deploy/tools/mact_launch -c deploy/configs/experiments/cluster_10_staging_32.yaml -s 2 \
#     -o runs/experiments/cluster_10_staging_32_s2
base: deploy/configs/cluster_10.yaml
output_dir: runs/experiments/cluster_10_staging_32
learner: {config: deploy/configs/experiments/train_10_staging_32.yaml}
discriminator: {config: deploy/configs/experiments/train_10_staging_32.yaml, idle_priority: false}   # as it ran then (cluster_10.yaml: true since RESULTS 38)
actors: {config: deploy/configs/experiments/train_10_staging_32.yaml}

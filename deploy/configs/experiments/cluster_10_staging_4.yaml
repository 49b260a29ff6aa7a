# Experiment (docs/RESULTS.md section 19): the README's local cluster
# (cluster_10.yaml) reading experiments/train_10_staging_4.yaml (the learner
# pauses the actors at 4 staged chunks instead of 256).
#   build/deploy/tools/mact_launch -c deploy/configs/experiments/cluster_10_staging_4.yaml -s 1 \
#     -o runs/experiments/cluster_10_staging_4_s1
base: deploy/configs/cluster_10.yaml
output_dir: runs/experiments/cluster_10_staging_4
learner: {config: deploy/configs/experiments/train_10_staging_4.yaml}
discriminator: {config: deploy/configs/experiments/train_10_staging_4.yaml, idle_priority: false}   # as it ran then (cluster_10.yaml: true since RESULTS 38)
actors: {config: deploy/configs/experiments/train_10_staging_4.yaml}

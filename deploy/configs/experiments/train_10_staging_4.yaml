# Experiment (docs/RESULTS.md section 19): the default recipe
# (deploy/configs/train_10.yaml) on the cluster with the learner pausing the
# actors at 4 staged chunks instead of 256, for a smaller policy lag:
#   build/deploy/tools/mact_launch -c deploy/configs/experiments/cluster_10_staging_4.yaml -s 1 \
#     -o runs/experiments/cluster_10_staging_4_s1
base: deploy/configs/train_10.yaml
output_dir: runs/experiments/train_10_staging_4
service:
  staging_high_water: 4       # EXPERIMENT: chunks (default 256)

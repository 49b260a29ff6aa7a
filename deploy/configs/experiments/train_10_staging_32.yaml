# Experiment (docs/RESULTS.md section 19): the default recipe
# (deploy/configs/train_10.yaml) on the cluster with the learner pausing the
# actors at 32 staged chunks instead of 256, for a smaller policy lag:
#   build/deploy/tools/mact_launch -c deploy/configs/experiments/cluster_10_staging_32.yaml -s 2 \
#     -o runs/experiments/cluster_10_staging_32_s2
base: deploy/configs/train_10.yaml
output_dir: runs/experiments/train_10_staging_32
service:
  staging_high_water: 32      # EXPERIMENT: chunks (default 256)

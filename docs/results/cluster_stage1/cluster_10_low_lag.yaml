# Probe (docs/RESULTS.md section 22): the README's local cluster with a small
# policy lag (train_10_low_lag.yaml).
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c docs/results/cluster_stage1/cluster_10_low_lag.yaml -s 3 -o runs/probes/cluster_low_lag_s3'
base: deploy/configs/cluster_10.yaml
output_dir: runs/probes/cluster_low_lag
learner: {config: docs/results/cluster_stage1/train_10_low_lag.yaml}                  # PROBE
discriminator: {config: docs/results/cluster_stage1/train_10_low_lag.yaml}            # PROBE
actors: {config: docs/results/cluster_stage1/train_10_low_lag.yaml}                   # PROBE

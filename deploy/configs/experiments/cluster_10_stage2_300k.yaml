# Experiment (docs/RESULTS.md section 25): the README's local cluster with a
# second stage of 300k env steps (train_10_cluster_stage2_300k.yaml).
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c deploy/configs/experiments/cluster_10_stage2_300k.yaml -s 20 -o runs/cluster_stage2_300k_s20'
base: deploy/configs/cluster_10.yaml
output_dir: runs/experiments/cluster_10_stage2_300k
learner: {config: deploy/configs/experiments/train_10_cluster_stage2_300k.yaml}
discriminator: {config: deploy/configs/experiments/train_10_cluster_stage2_300k.yaml}
actors: {config: deploy/configs/experiments/train_10_cluster_stage2_300k.yaml}

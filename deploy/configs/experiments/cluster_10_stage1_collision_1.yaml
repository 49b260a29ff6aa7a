# Experiment (docs/RESULTS.md section 25): the README's local cluster with the
# first stage's collision cost at -1.0 (train_10_cluster_stage1_collision_1.yaml).
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c deploy/configs/experiments/cluster_10_stage1_collision_1.yaml -s 23 -o runs/cluster_stage1_collision_1_s23'
base: deploy/configs/cluster_10.yaml
output_dir: runs/experiments/cluster_10_stage1_collision_1
learner: {config: deploy/configs/experiments/train_10_cluster_stage1_collision_1.yaml}
discriminator: {config: deploy/configs/experiments/train_10_cluster_stage1_collision_1.yaml}
actors: {config: deploy/configs/experiments/train_10_cluster_stage1_collision_1.yaml}

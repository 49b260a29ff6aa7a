# Experiment (docs/RESULTS.md section 24): the README's local cluster with a
# first stage of 450k env steps (train_10_cluster_stage1_450k.yaml).
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c deploy/configs/experiments/cluster_10_stage1_450k.yaml -s 16 -o runs/cluster_stage1_450k_s16'
base: deploy/configs/cluster_10.yaml
output_dir: runs/experiments/cluster_10_stage1_450k
learner: {config: deploy/configs/experiments/train_10_cluster_stage1_450k.yaml}
discriminator: {config: deploy/configs/experiments/train_10_cluster_stage1_450k.yaml, idle_priority: false}   # as it ran then (cluster_10.yaml: true since RESULTS 38)
actors: {config: deploy/configs/experiments/train_10_cluster_stage1_450k.yaml}

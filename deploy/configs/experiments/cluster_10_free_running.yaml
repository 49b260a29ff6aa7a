# Experiment (docs/RESULTS.md sections 27-32): the README's local cluster as
# shipped until section 32: free-running actors (train_10_cluster_free_running.yaml)
# and the discriminator under SCHED_IDLE, 575-602 s a run (1.46x one process),
# about two runs in three inside issue 12's target.
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c deploy/configs/experiments/cluster_10_free_running.yaml -s 1 -o runs/cluster_free_running_s1'
base: deploy/configs/cluster_10.yaml
output_dir: runs/experiments/cluster_10_free_running
learner: {config: deploy/configs/experiments/train_10_cluster_free_running.yaml}
discriminator: {config: deploy/configs/experiments/train_10_cluster_free_running.yaml, idle_priority: true}
actors: {config: deploy/configs/experiments/train_10_cluster_free_running.yaml}

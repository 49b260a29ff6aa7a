# Experiment (docs/RESULTS.md sections 32-37): the README's local cluster as
# shipped from section 32 to section 38: the actors clocked by the learner as
# one process steps (train_10_cluster_clocked.yaml) and the discriminator at
# normal priority: under SCHED_IDLE it fell ~2,000 steps behind the clocked
# learner (RESULTS 32).
# 1.17-1.33x one process's wall-clock (RESULTS 33), 639 s with section 37's
# binaries (1.29x); 15 of 22 runs inside issue 12's target.
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c deploy/configs/experiments/cluster_10_clocked.yaml -s 1 -o runs/cluster_clocked_s1'
base: deploy/configs/cluster_10.yaml
output_dir: runs/experiments/cluster_10_clocked
learner: {config: deploy/configs/experiments/train_10_cluster_clocked.yaml}
discriminator: {config: deploy/configs/experiments/train_10_cluster_clocked.yaml, idle_priority: false}
actors: {config: deploy/configs/experiments/train_10_cluster_clocked.yaml}

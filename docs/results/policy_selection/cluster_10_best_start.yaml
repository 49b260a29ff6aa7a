# Probe (docs/RESULTS.md section 23): the README's local cluster with the second
# stage started from the first stage's best state (train_10_cluster_best_start.yaml).
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c docs/results/policy_selection/cluster_10_best_start.yaml -s 12 -o runs/probes/cluster_best_start_s12'
base: deploy/configs/cluster_10.yaml
output_dir: runs/probes/cluster_best_start
learner: {config: docs/results/policy_selection/train_10_cluster_best_start.yaml}        # PROBE
discriminator: {config: docs/results/policy_selection/train_10_cluster_best_start.yaml}  # PROBE
actors: {config: docs/results/policy_selection/train_10_cluster_best_start.yaml}         # PROBE

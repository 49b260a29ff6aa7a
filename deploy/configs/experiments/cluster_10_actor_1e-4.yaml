# The README's cluster with its recipe until docs/RESULTS.md section 27
# (train_10_cluster_actor_1e-4.yaml: the first stage's actor at 1e-4, the
# service's default hand-over):
#   build/deploy/tools/mact_launch -c deploy/configs/experiments/cluster_10_actor_1e-4.yaml -s SEED
base: deploy/configs/cluster_10.yaml
output_dir: runs/experiments/cluster_10_actor_1e-4
learner: {config: deploy/configs/experiments/train_10_cluster_actor_1e-4.yaml}        # EXPERIMENT
discriminator: {config: deploy/configs/experiments/train_10_cluster_actor_1e-4.yaml}  # EXPERIMENT
actors: {config: deploy/configs/experiments/train_10_cluster_actor_1e-4.yaml}         # EXPERIMENT

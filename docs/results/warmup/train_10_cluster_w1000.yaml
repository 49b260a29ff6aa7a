# Probe (issue 11, session 18): the cluster recipe with each of the two
# actors warming up for 1,000 random env steps, so that the learner gets
# one process's 2,000 random env steps in all instead of 4,000.
# Written for the binaries of its runs (b179e7d), where each actor took all
# of warmup_env_steps; since b48e60f an actor takes its arenas' share and
# deploy/configs/cluster_10.yaml does this by itself (with this file: 500 each).
base: deploy/configs/train_10_cluster.yaml
output_dir: runs/train_10_cluster_w1000
warmup_env_steps: 1000          # PROBE (train_10.yaml: 2000, per actor)

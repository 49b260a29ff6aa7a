# Probe (session 15): the cluster's recipe with each of the two actors doing 1,000 random
# warm-up env steps (2,000 in all, as one process does) instead of 2,000 each.
# (Written for the binaries before b48e60f, where each actor took all of
# warmup_env_steps: 1,000 here meant 2,000 random env steps in all, one
# process's. Since b48e60f the shipped recipe does that by itself.)
base: deploy/configs/train_10_cluster.yaml
output_dir: runs/probe_train_10_cluster_warmup_1000
warmup_env_steps: 1000          # PROBE (reference_10.yaml: 2000, per actor)

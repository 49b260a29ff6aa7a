# Probe (session 15): the README's cluster running docs/results/hand_over/train_10_cluster_warmup_1000.yaml.
base: deploy/configs/cluster_10.yaml
output_dir: runs/probe_cluster_10_warmup_1000
learner: {config: docs/results/hand_over/train_10_cluster_warmup_1000.yaml}        # PROBE
discriminator: {config: docs/results/hand_over/train_10_cluster_warmup_1000.yaml}  # PROBE
actors: {config: docs/results/hand_over/train_10_cluster_warmup_1000.yaml}         # PROBE

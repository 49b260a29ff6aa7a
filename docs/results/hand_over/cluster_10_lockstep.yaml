# Probe (session 15): the README's cluster running docs/results/hand_over/train_10_lockstep.yaml.
base: deploy/configs/cluster_10.yaml
output_dir: runs/probe_cluster_10_lockstep
learner: {config: docs/results/hand_over/train_10_lockstep.yaml}        # PROBE
discriminator: {config: docs/results/hand_over/train_10_lockstep.yaml}  # PROBE
actors: {config: docs/results/hand_over/train_10_lockstep.yaml}         # PROBE

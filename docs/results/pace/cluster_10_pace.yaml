base: deploy/configs/cluster_10.yaml
output_dir: runs/cluster_10_pace
learner: {config: docs/results/pace/train_10_cluster_pace.yaml}                  # PROBE
discriminator: {config: docs/results/pace/train_10_cluster_pace.yaml}            # PROBE
actors: {config: docs/results/pace/train_10_cluster_pace.yaml}                   # PROBE

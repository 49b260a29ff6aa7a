base: deploy/configs/cluster_10.yaml
output_dir: runs/cluster_10_w1000
learner: {config: docs/results/warmup/train_10_cluster_w1000.yaml}                  # PROBE
discriminator: {config: docs/results/warmup/train_10_cluster_w1000.yaml}            # PROBE
actors: {config: docs/results/warmup/train_10_cluster_w1000.yaml}                   # PROBE

base: deploy/configs/cluster_10.yaml
output_dir: runs/cluster_10_betamin
learner: {config: probe/train_10_cluster_betamin.yaml}                  # PROBE
discriminator: {config: probe/train_10_cluster_betamin.yaml}            # PROBE
actors: {config: probe/train_10_cluster_betamin.yaml}                   # PROBE

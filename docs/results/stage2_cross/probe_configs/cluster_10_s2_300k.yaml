base: deploy/configs/cluster_10.yaml
output_dir: runs/cluster_10_s2_300k
learner: {config: probe/train_10_cluster_s2_300k.yaml}                  # PROBE
discriminator: {config: probe/train_10_cluster_s2_300k.yaml}            # PROBE
actors: {config: probe/train_10_cluster_s2_300k.yaml}                   # PROBE

base: deploy/configs/cluster_10.yaml
output_dir: runs/cluster_10_cool
learner: {config: probe/train_10_cluster_cool.yaml}                  # PROBE
discriminator: {config: probe/train_10_cluster_cool.yaml}            # PROBE
actors: {config: probe/train_10_cluster_cool.yaml}                   # PROBE

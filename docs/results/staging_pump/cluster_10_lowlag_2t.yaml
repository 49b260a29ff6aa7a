base: deploy/configs/cluster_10.yaml
output_dir: runs/probe_cluster_10_lowlag_2t
learner: {config: deploy/configs/probe/train_10_lowlag.yaml, extra_args: [--update-threads, "2"]}
discriminator: {config: deploy/configs/probe/train_10_lowlag.yaml, idle_priority: true}
actors: {config: deploy/configs/probe/train_10_lowlag.yaml}

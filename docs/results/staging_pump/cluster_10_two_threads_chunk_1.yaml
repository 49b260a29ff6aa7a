base: deploy/configs/experiments/cluster_10_two_update_threads.yaml
output_dir: runs/probe_cluster_10_two_threads_chunk_1
learner: {config: deploy/configs/probe/train_10_cluster_chunk_1.yaml}
discriminator: {config: deploy/configs/probe/train_10_cluster_chunk_1.yaml}
actors: {config: deploy/configs/probe/train_10_cluster_chunk_1.yaml}

# Probe: the cluster's recipe with every step its own chunk (each step reaches the learner at once)
base: deploy/configs/train_10_cluster.yaml
output_dir: runs/probe_train_10_cluster_chunk_1
service: {chunk_length: 1}

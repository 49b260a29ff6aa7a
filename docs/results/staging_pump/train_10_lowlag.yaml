# Probe: train_10.yaml (mact_train's recipe, first-stage actor 3e-4) on the cluster with a short queue
base: deploy/configs/train_10.yaml
output_dir: runs/probe_train_10_lowlag
service: {chunk_length: 10, staging_high_water: 16}

# The local cluster of cluster_10.yaml on the reference single stage
# (reference_10.yaml: tolerance M = 0.1, no slot guard), as docs/BENCHMARKS.md
# and docs/RESULTS.md section 11 measured it against the in-process trainer:
#   build/deploy/tools/mact_launch -c deploy/configs/cluster_10_reference.yaml
base: deploy/configs/cluster_10.yaml
output_dir: runs/cluster_10_reference
learner: {config: deploy/configs/reference_10.yaml}
discriminator: {config: deploy/configs/reference_10.yaml}
actors: {config: deploy/configs/reference_10.yaml}

# Probe (docs/RESULTS.md section 22): the README's local cluster with the first
# stage's actor at 1e-4 (train_10_alr1e-4.yaml).
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c docs/results/cluster_stage1/cluster_10_alr1e-4.yaml -s 2 -o runs/probes/cluster_alr1e-4_s2'
base: deploy/configs/cluster_10.yaml
output_dir: runs/probes/cluster_alr1e-4
learner: {config: docs/results/cluster_stage1/train_10_alr1e-4.yaml}                  # PROBE
discriminator: {config: docs/results/cluster_stage1/train_10_alr1e-4.yaml}            # PROBE
actors: {config: docs/results/cluster_stage1/train_10_alr1e-4.yaml}                   # PROBE

# Probe (docs/RESULTS.md section 21): the README's local cluster running the first
# stage alone with beta held at 0.3 or above (stage1_beta_min_0.3.yaml).
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c docs/results/stage2_actor_lr/cluster_10_stage1_beta_min_0.3.yaml -s 1 -o runs/probes/cluster_stage1_beta_min_0.3_s1'
base: deploy/configs/cluster_10.yaml
output_dir: runs/probes/cluster_stage1_beta_min_0.3
learner: {config: docs/results/stage2_actor_lr/stage1_beta_min_0.3.yaml}                  # PROBE
discriminator: {config: docs/results/stage2_actor_lr/stage1_beta_min_0.3.yaml}            # PROBE
actors: {config: docs/results/stage2_actor_lr/stage1_beta_min_0.3.yaml}                   # PROBE

# Probe (docs/RESULTS.md section 21): the README's local cluster running the first
# stage alone (docs/results/stage2_collapse/stage1_only.yaml) with ONE actor stepping
# all 4 arenas, as one process does (and one actor's 2,000 random warm-up steps):
# is it the two actors?
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c docs/results/stage2_actor_lr/cluster_10_stage1_one_actor.yaml -s 1 -o runs/probes/cluster_stage1_one_actor_s1'
base: deploy/configs/cluster_10.yaml
output_dir: runs/probes/cluster_stage1_one_actor
learner: {config: docs/results/stage2_collapse/stage1_only.yaml}                           # PROBE: first stage alone
discriminator: {config: docs/results/stage2_collapse/stage1_only.yaml}                     # PROBE
actors: {count: 1, config: docs/results/stage2_collapse/stage1_only.yaml, extra_args: [--arenas, '4']}   # PROBE: 1 actor x 4 arenas

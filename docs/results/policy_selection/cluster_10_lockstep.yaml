# Probe (docs/RESULTS.md section 23): the README's local cluster running
# train_10_lockstep.yaml (mact_train's recipe, the service held close to one process).
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c docs/results/policy_selection/cluster_10_lockstep.yaml -s 12 -o runs/probes/cluster_lockstep_s12'
base: deploy/configs/cluster_10.yaml
output_dir: runs/probes/cluster_lockstep
learner: {config: docs/results/policy_selection/train_10_lockstep.yaml}        # PROBE
discriminator: {config: docs/results/policy_selection/train_10_lockstep.yaml}  # PROBE
actors: {config: docs/results/policy_selection/train_10_lockstep.yaml}         # PROBE

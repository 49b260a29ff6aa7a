# Experiment (docs/RESULTS.md sections 27-32): the cluster's recipe as shipped
# until section 32, the actors free-running behind the staging mark: a policy
# every 50 updates, no pace, a rate band of 20 updates, the update count and
# beta once a second (the actors' policy ~1 version, ~45 updates, old). 25 of 36 runs
# inside issue 12's target (sections 28-31) against 9 of 10 clocked (section 32).
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c deploy/configs/experiments/cluster_10_free_running.yaml -s 1 -o runs/cluster_free_running_s1'
base: deploy/configs/train_10_cluster.yaml
output_dir: runs/experiments/train_10_cluster_free_running
service:
  policy_every: 50              # EXPERIMENT (recipe 4)
  env_steps_per_policy: 0       # EXPERIMENT (recipe 2)
  rate_error_buffer: 20         # EXPERIMENT (recipe 1)
  update_count_period: 0.0      # EXPERIMENT (recipe 0.01)
  beta_period: 1.0              # EXPERIMENT (recipe 0.005)

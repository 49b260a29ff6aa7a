# Experiment (docs/RESULTS.md sections 32-37): the cluster's recipe
# (train_10_cluster.yaml) with the actors clocked by the learner as one
# process steps, the README's default from section 32 to section 38. The
# learner publishes a policy every 4 updates, the 4 env steps of one step of
# cluster_10.yaml's two 2-arena actors, and each version buys each actor one
# step of its 2 arenas; the learner keeps within 1 update of one per env step.
# So an actor acts with the policy after the updates for the step before (0.8
# versions, ~3 updates, on the mean; one process 0-4 updates). The learner's
# update count (an extra stats sample every 10 ms) and beta (every 5 ms)
# travel at 100-200 Hz instead of once a second, so the discriminator steps
# and beta reaches the learner as in one process. With other actor counts or
# arenas keep
#   policy_every = env_steps_per_policy x actors x updates_per_env_step
# (env_steps_per_policy = the arenas of one actor). Measured: 15 of 22 runs
# inside issue 12's target, 639 s a run with section 37's binaries (1.29x one
# process); free-running (the default) 33 of 49, 1.55x (RESULTS 38, 39). Run:
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c deploy/configs/experiments/cluster_10_clocked.yaml -s 1 -o runs/cluster_clocked_s1'
base: deploy/configs/train_10_cluster.yaml
output_dir: runs/experiments/train_10_cluster_clocked
service:
  policy_every: 4               # EXPERIMENT (recipe 50): one per step of both actors
  env_steps_per_policy: 2       # EXPERIMENT (recipe 0: unpaced)
  rate_error_buffer: 1          # EXPERIMENT (recipe 20)
  update_count_period: 0.01     # EXPERIMENT (recipe 0: once per stats_period, 1 s)
  beta_period: 0.005            # EXPERIMENT (recipe 1)

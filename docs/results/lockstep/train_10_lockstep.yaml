# Probe (session 20): the cluster's recipe (train_10_cluster.yaml) clocked by the learner as one
# process is: each policy version buys each 2-arena actor one step (2 env steps), the learner
# publishes a version every 4 updates (the 4 env steps of one step of both actors) and keeps
# within 1 update of one per env step; beta and the update count travel at 100-200 Hz instead of
# once a second. So the actors act with the policy after the updates of the step before (lag
# 0-1 versions of 4 updates, one process's 0-4 updates) and beta follows the discriminator's
# steps as one process's does.
base: deploy/configs/train_10_cluster.yaml
output_dir: runs/lockstep_10
service:
  policy_every: 4               # PROBE (recipe 50): one version per step of both actors
  env_steps_per_policy: 2       # PROBE (recipe 0): one step of an actor's 2 arenas per version
  rate_error_buffer: 1          # PROBE (recipe 20)
  stats_period: 0.01            # PROBE (default 1): the discriminator hears the update count at 100 Hz
  beta_period: 0.005            # PROBE (default 1): beta published at up to 200 Hz

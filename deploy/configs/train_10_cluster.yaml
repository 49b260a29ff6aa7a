# MACT's measured recipe on 10 agents for the local cluster (the README's first
# command: deploy/configs/cluster_10.yaml points its learner, discriminator and
# actors here). It is train_10.yaml, mact_train's recipe, unchanged - the same
# two stages, the same learning rates - plus how the service hands the steps
# over, clocked as one process steps (docs/RESULTS.md sections 27 and 32;
# docs/CLUSTER.md, "Clocked as one process"):
#   build/deploy/tools/mact_launch -c deploy/configs/cluster_10.yaml -s 1
# Every step travels as its own chunk. The learner publishes a policy every 4
# updates, the 4 env steps of one step of cluster_10.yaml's two 2-arena actors,
# and each version buys each actor one step of its 2 arenas; the learner keeps
# within 1 update of one per env step. So an actor acts with the policy after
# the updates for the step before (0.8 versions, ~3 updates, on the mean; one
# process 0-4 updates). The learner's update count (an extra stats sample
# every 10 ms) and beta (every 5 ms) travel at 100-200 Hz instead of once a
# second, so the discriminator steps and beta reaches the learner as in one
# process. Section 32 ran these settings with stats at 100 Hz (stats_period
# 0.01, before update_count_period existed): the same samples for the
# discriminator and the actors, the monitor's rates per 10 ms. Each actor
# takes its 2 arenas' share of warmup_env_steps (1,000 of 2,000), so the
# learner gets one process's random warm-up. With other actor counts or arenas keep
#   policy_every = env_steps_per_policy x actors x updates_per_env_step
# (env_steps_per_policy = the arenas of one actor): more actors than that
# wait at the staging mark, with more lag. Unclocked (policy every 50
# updates, band 20, no pace, sections 27-31 and 37: 26 of 38 runs inside
# issue 12's target, 1.50x one process in section 37; clocked, fifteen of
# twenty-two, 1.29x): experiments/train_10_cluster_free_running.yaml.
base: deploy/configs/train_10.yaml
output_dir: runs/train_10_cluster
service:
  chunk_length: 1               # steps per chunk (default 50: the transport's benchmark setting)
  staging_high_water: 64        # staged chunks above which the actors pause (default 256)
  policy_every: 4               # updates between policies (default 50): one per step of both actors
  env_steps_per_policy: 2       # env steps an actor takes per policy version (default 0: unpaced)
  rate_error_buffer: 1          # updates the learner may drift from one per env step (default 500)
  update_count_period: 0.01     # seconds between the learner's update-count samples: the discriminator's step clock (default 0: once per stats_period, 1 s)
  beta_period: 0.005            # seconds between beta samples (default 1)

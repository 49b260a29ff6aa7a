# Probe (issue 11, session 18): the cluster recipe with the policy published
# every 10 updates and each actor pacing itself by the versions, so that the
# steps reach the learner ~12 updates after they were acted instead of ~45.
# Its runs used a debug build of b179e7d (debug_build.diff, MACT_DBG_PACE=3:
# at most 3 steps of the actor's 2 arenas per version); with the shipped
# pace (0049abc) that is env_steps_per_policy 6, below.
base: deploy/configs/train_10_cluster.yaml
output_dir: runs/train_10_cluster_pace
service:
  policy_every: 10              # PROBE (default 50)
  env_steps_per_policy: 6       # PROBE (the runs: MACT_DBG_PACE=3 instead)

# MACT's measured recipe on 10 agents for the local cluster (the README's first
# command: deploy/configs/cluster_10.yaml points its learner, discriminator and
# actors here). It is train_10.yaml, mact_train's recipe, unchanged - the same
# two stages, the same learning rates - plus how the service hands the steps
# over (docs/RESULTS.md section 27):
#   build/deploy/tools/mact_launch -c deploy/configs/cluster_10.yaml -s 1
# Every step travels as its own chunk, the learner pauses the actors above 64
# staged chunks (they overshoot it: ~300 staged at an ingest, docs/RESULTS.md
# section 30) and keeps its updates within 20 of one per env step, so the
# actors act with a policy about one version (~45 updates) old, near one
# process's 0-4. Each actor takes its 2 arenas' share of warmup_env_steps
# (1,000 of 2,000), so the learner gets one process's random warm-up. With the service's defaults (50-step chunks, a mark of
# 256, a band of 500) the actors' policy was ~23 versions old, and the first
# stage ended with 2-3 times one process's contact; at 3e-4 it oscillated, so
# until section 27 the cluster ran the first stage's actor at 1e-4
# (experiments/train_10_cluster_actor_1e-4.yaml), inside issue 12's target on
# twelve of twenty-seven runs. This file: section 27's runs; side by side with one
# process on seventeen seeds: sections 28-29 (twelve inside), and with the
# warm-up share: sections 30-31 (eleven inside; one process all seventeen).
base: deploy/configs/train_10.yaml
output_dir: runs/train_10_cluster
service:
  chunk_length: 1               # steps per chunk (default 50: the transport's benchmark setting)
  staging_high_water: 64        # staged chunks above which the actors pause (default 256)
  rate_error_buffer: 20         # updates the learner may drift from one per env step (default 500)

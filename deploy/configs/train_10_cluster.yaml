# MACT's measured recipe on 10 agents for the local cluster (the README's first
# command: deploy/configs/cluster_10.yaml points its learner, discriminator and
# actors here). It is train_10.yaml, mact_train's recipe, unchanged - the same
# two stages, the same learning rates - plus how the service hands the steps
# over (docs/RESULTS.md sections 27, 37 and 38; docs/CLUSTER.md, "Free-running
# actors"):
#   build/deploy/tools/mact_launch -c deploy/configs/cluster_10.yaml -s 1
# Every step travels as its own chunk, and the actors run free behind a
# staging mark of 64 chunks: they step with the newest policy the learner has
# published (one every 50 updates, the service's default; ~1 version, ~50
# updates, old) and pause only when the learner has 64 chunks waiting. The
# learner keeps within 20 updates of one per env step. Each actor takes its 2
# arenas' share of warmup_env_steps (1,000 of 2,000), so the learner gets one
# process's random warm-up. Measured: 33 of 49 runs inside issue 12's target
# (sections 27-31, 37-39; one process 30 of 33 runs), 506-555 s a run with the
# binaries of sections 38-39 (1.55x one process's 824 s on the mean). Clocked as one process steps (a policy per step
# of both actors, sections 32-36: 15 of 22 runs inside, 1.29x; docs/CLUSTER.md,
# "Clocked as one process"): experiments/train_10_cluster_clocked.yaml.
base: deploy/configs/train_10.yaml
output_dir: runs/train_10_cluster
service:
  chunk_length: 1               # steps per chunk (default 50: the transport's benchmark setting)
  staging_high_water: 64        # staged chunks above which the actors pause (default 256)
  rate_error_buffer: 20         # updates the learner may drift from one per env step (default 500)

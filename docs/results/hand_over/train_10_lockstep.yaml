# Probe (session 15): mact_train's recipe (train_10.yaml, first-stage actor 3e-4, as in one
# process) on the cluster with the service held close to one process: every step its own chunk,
# the actors paused at 64 staged chunks (about 3 env steps of 2 arenas), the rate band 20 updates.
# Section 23's lockstep probe (seed 12, before the staging mark held) with the fixed learner.
base: deploy/configs/train_10.yaml
output_dir: runs/probe_train_10_lockstep
service:
  chunk_length: 1               # PROBE (default 50)
  staging_high_water: 64        # PROBE (default 256)
  rate_error_buffer: 20         # PROBE (default 500)

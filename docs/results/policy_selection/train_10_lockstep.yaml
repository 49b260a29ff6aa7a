# Probe (docs/RESULTS.md section 23): mact_train's recipe (deploy/configs/train_10.yaml,
# both stages as shipped, the first stage's actor at 3e-4) on the cluster with
# the service held close to one process: every step its own chunk (in one
# process, 50-step chunks alone moved the first stage towards the cluster's
# contact, section 20), the actors paused at 64 staged chunks (about 3 env
# steps of 2 arenas), the rate limiter's band 20 updates.
base: deploy/configs/train_10.yaml
output_dir: runs/probes/train_10_lockstep
service:
  chunk_length: 1               # PROBE (default 50)
  staging_high_water: 64        # PROBE (default 256)
  rate_error_buffer: 20         # PROBE (default 500)

# Probe (docs/RESULTS.md section 22): deploy/configs/train_10.yaml (both stages, as
# shipped) with every source of the service's policy lag made small: 10-step
# chunks, the learner pausing the actors at 4 staged chunks, the rate limiter's
# band 50 updates (one policy version) instead of 500.
base: deploy/configs/train_10.yaml
output_dir: runs/probes/train_10_low_lag
service:
  chunk_length: 10              # PROBE (default 50)
  staging_high_water: 4         # PROBE (default 256)
  rate_error_buffer: 50         # PROBE (default 500)

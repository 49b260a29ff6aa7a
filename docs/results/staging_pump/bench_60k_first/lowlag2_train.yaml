base: deploy/configs/reference_10.yaml
service: {chunk_length: 10, staging_high_water: 4, policy_every: 10, rate_error_buffer: 50}

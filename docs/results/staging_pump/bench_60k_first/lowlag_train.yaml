base: deploy/configs/reference_10.yaml
service: {chunk_length: 10, staging_high_water: 16, policy_every: 10}

base: deploy/configs/reference_10.yaml
service: {chunk_length: 1, staging_high_water: 64, rate_error_buffer: 20}

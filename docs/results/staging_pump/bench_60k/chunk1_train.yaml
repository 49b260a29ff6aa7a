base: deploy/configs/reference_10.yaml
service: {chunk_length: 1}

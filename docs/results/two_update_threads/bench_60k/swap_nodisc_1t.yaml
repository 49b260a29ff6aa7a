base: /work/runs/s13/swap.yaml
discriminator: {enabled: false}
learner: {config: deploy/configs/reference_10.yaml, extra_args: [-n, "60000", --update-threads, "1"]}

base: /work/runs/s13/swap.yaml
discriminator: {enabled: false}

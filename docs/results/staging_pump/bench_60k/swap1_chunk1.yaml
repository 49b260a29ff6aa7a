base: /work/runs/s14/swap1.yaml
learner: {config: /work/runs/s14/chunk1_train.yaml}
discriminator: {config: /work/runs/s14/chunk1_train.yaml}
actors: {config: /work/runs/s14/chunk1_train.yaml}

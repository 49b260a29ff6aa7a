base: /work/runs/s14/swap2.yaml
learner: {config: /work/runs/s14/lowlag2_train.yaml}
discriminator: {config: /work/runs/s14/lowlag2_train.yaml}
actors: {config: /work/runs/s14/lowlag2_train.yaml}

base: deploy/configs/cluster_10_reference.yaml
learner: {config: /work/runs/s15/ab/handover_train.yaml, extra_args: [-n, "60000"]}
discriminator: {config: /work/runs/s15/ab/handover_train.yaml, idle_priority: true}
actors: {config: /work/runs/s15/ab/handover_train.yaml}

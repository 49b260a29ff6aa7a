base: deploy/configs/cluster_10_reference.yaml
learner: {config: RUNDIR/p10_train.yaml, extra_args: [-n, "60000"]}
discriminator: {config: RUNDIR/p10_train.yaml, idle_priority: true}
actors: {config: RUNDIR/p10_train.yaml}

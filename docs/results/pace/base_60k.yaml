base: deploy/configs/cluster_10_reference.yaml
learner: {config: RUNDIR/base_train.yaml, extra_args: [-n, "60000"]}
discriminator: {config: RUNDIR/base_train.yaml, idle_priority: true}
actors: {config: RUNDIR/base_train.yaml}

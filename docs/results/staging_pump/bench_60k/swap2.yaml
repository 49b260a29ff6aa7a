base: deploy/configs/cluster_10_reference.yaml
learner: {config: deploy/configs/reference_10.yaml, extra_args: [-n, "60000", --update-threads, "2"]}
discriminator: {idle_priority: true}

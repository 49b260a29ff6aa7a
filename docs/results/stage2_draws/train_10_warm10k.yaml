# Probe: the recipe with a critic warm-up of 10k updates in the second stage.
base: deploy/configs/train_10.yaml
stages: {stage2: {critic_warmup_updates: 10000}}

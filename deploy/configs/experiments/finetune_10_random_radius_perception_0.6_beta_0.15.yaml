# Experiment (docs/RESULTS.md section 17b, probe): finetune_10_random_radius_perception_0.6.yaml
# with beta starting where the first stage left it (0.14-0.15) instead of 1.
base: deploy/configs/experiments/finetune_10_random_radius_perception_0.6.yaml
output_dir: runs/experiments/finetune_10_random_radius_perception_0.6_beta_0.15
mixup:
  initial_beta: 0.15          # EXPERIMENT: the reference starts at 1

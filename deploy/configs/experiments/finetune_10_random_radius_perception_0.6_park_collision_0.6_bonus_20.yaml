# Experiment (docs/RESULTS.md section 34): finetune_10_random_radius_perception_0.6_park_collision_0.6.yaml
# with a terminal arrival worth 20 instead of 5.
base: deploy/configs/experiments/finetune_10_random_radius_perception_0.6_park_collision_0.6.yaml
scenario: deploy/configs/experiments/scenario_10_random_radius_perception_0.6_park_collision_0.6_bonus_20.yaml  # EXPERIMENT
output_dir: runs/experiments/finetune_10_random_radius_perception_0.6_park_collision_0.6_bonus_20

# Experiment (docs/RESULTS.md section 34): train_10_random_radius_perception_0.6_park_collision_0.6.yaml
# with a terminal arrival worth 20 instead of 5:
#   build/learner/mact_train -c deploy/configs/experiments/train_10_random_radius_perception_0.6_park_collision_0.6_bonus_20.yaml -s 1 \
#     -o runs/experiments/train_10_random_radius_perception_0.6_park_collision_0.6_bonus_20_s1
base: deploy/configs/experiments/train_10_random_radius_perception_0.6_park_collision_0.6.yaml
output_dir: runs/experiments/train_10_random_radius_perception_0.6_park_collision_0.6_bonus_20
stages:
  stage1:
    scenario: deploy/configs/experiments/scenario_10_random_radius_perception_0.6_park_collision_0.6_bonus_20.yaml  # EXPERIMENT

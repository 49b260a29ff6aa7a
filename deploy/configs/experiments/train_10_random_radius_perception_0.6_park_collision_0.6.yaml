# Experiment (docs/RESULTS.md section 34): train_10_random_radius_perception_0.6_park.yaml
# with c_collision -0.6 (a contact costs more than a step's best progress):
#   build/learner/mact_train -c deploy/configs/experiments/train_10_random_radius_perception_0.6_park_collision_0.6.yaml -s 1 \
#     -o runs/experiments/train_10_random_radius_perception_0.6_park_collision_0.6_s1
base: deploy/configs/experiments/train_10_random_radius_perception_0.6_park.yaml
output_dir: runs/experiments/train_10_random_radius_perception_0.6_park_collision_0.6
stages:
  stage1:
    scenario: deploy/configs/experiments/scenario_10_random_radius_perception_0.6_park_collision_0.6.yaml  # EXPERIMENT

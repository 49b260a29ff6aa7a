# Experiment (docs/RESULTS.md section 17): section 15c's recipe
# (recipe_10_random_radius.yaml: random arenas with 8-10 robots and the
# cylinders' radii observed; stage 1 600k env steps, M = 2e-5, the slot guard;
# stage 2 c_collision -0.6, 300k) with a wider perception: 0.6 m instead of
# 0.4 m and 5 cylinder slots instead of 3 (obs dim 66):
#   build/learner/mact_train -c deploy/configs/experiments/recipe_10_random_radius_perception_0.6.yaml -s 1 \
#     -o runs/experiments/recipe_10_random_radius_perception_0.6_s1
# Evaluate on experiments/heldout_layouts_radius_perception_0.6.yaml and
# experiments/scenario_10_radius_perception_0.6.yaml (the same arenas, this observation).
base: deploy/configs/experiments/recipe_10_random_radius.yaml
output_dir: runs/experiments/recipe_10_random_radius_perception_0.6
stages:                       # a list replaces the base's: both stages restated, their scenarios changed
  - name: stage1
    scenario: deploy/configs/experiments/scenario_10_random_radius_perception_0.6.yaml
    env_steps: 600000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0
  - name: stage2
    scenario: deploy/configs/experiments/scenario_10_random_radius_collision_0.6_perception_0.6.yaml
    env_steps: 300000
    warmup_env_steps: 0
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0

# Experiment (docs/RESULTS.md section 15): random arenas with 8-10 robots and
# the cylinders' radii in the observation; stage 1 as section 13's random-arena
# first stage (600k env steps, M = 2e-5, the slot guard), stage 2 as section
# 14c's milder second stage (c_collision -0.6, continue mode) but keeping
# stage 1's tolerance (14c's M = 3e-6 let beta collapse to its floor there):
#   build/learner/mact_train -c deploy/configs/experiments/recipe_10_random_radius.yaml -s 1 \
#     -o runs/experiments/recipe_10_random_radius_s1
# Evaluate on deploy/configs/heldout_layouts_radius.yaml and a radius variant of
# the paper's scenario (experiments/scenario_10_radius.yaml).
base: deploy/configs/train_10.yaml
output_dir: runs/experiments/recipe_10_random_radius
stages:                       # a list replaces the base's: both stages restated
  - name: stage1
    scenario: deploy/configs/experiments/scenario_10_random_radius.yaml
    env_steps: 600000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0
  - name: stage2
    scenario: deploy/configs/experiments/scenario_10_random_radius_collision_0.6.yaml
    env_steps: 300000
    warmup_env_steps: 0
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0

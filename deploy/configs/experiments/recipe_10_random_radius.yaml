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
stages:                       # patched by name (each key of a stage it changes)
  stage1:
    scenario: deploy/configs/experiments/scenario_10_random_radius.yaml
    env_steps: 600000
  stage2:
    scenario: deploy/configs/experiments/scenario_10_random_radius_collision_0.6.yaml
    train_arrival_mode: continue  # section 14c's milder stage: continue mode (train_10.yaml's stage 2: stop)
    env_steps: 300000
    beta_solver:
      tolerance: 2.0e-5           # stage 1's M and step (train_10.yaml's stage 2: 3e-6, 300)
      learning_rate: 50.0
    sac:
      actor_learning_rate: 3.0e-4 # stage 1's rate, as section 15's runs had (train_10.yaml's stage 2 since RESULTS 21: 5e-5)

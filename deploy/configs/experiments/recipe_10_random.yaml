# Experiment (docs/RESULTS.md section 13): MACT's measured recipe
# (recipe_10.yaml: the same two stages, the same keys) on a new random arena
# every episode instead of the paper's one layout. Evaluate on
# deploy/configs/heldout_layouts.yaml and scenario_10.yaml.
#   build/learner/mact_train -c deploy/configs/experiments/recipe_10_random.yaml -s 1 -o runs/recipe_10_random_s1
base: deploy/configs/experiments/recipe_10.yaml
output_dir: runs/experiments/recipe_10_random
stages:                         # a list replaces the base's: both stages restated, each with its scenario
  - name: stage1
    scenario: deploy/configs/experiments/scenario_10_random.yaml
    env_steps: 600000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0
  - name: stage2
    scenario: deploy/configs/experiments/scenario_10_random_stage2.yaml
    train_arrival_mode: stop
    env_steps: 300000
    warmup_env_steps: 0
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 3.0e-6
      learning_rate: 300.0

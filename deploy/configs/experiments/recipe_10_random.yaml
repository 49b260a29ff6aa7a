# Experiment (docs/RESULTS.md section 13): MACT's measured recipe
# (recipe_10.yaml: the same two stages, the same keys) on a new random arena
# every episode instead of the paper's one layout. Evaluate on
# deploy/configs/heldout_layouts.yaml and scenario_10.yaml.
#   build/learner/mact_train -c deploy/configs/experiments/recipe_10_random.yaml -s 1 -o runs/recipe_10_random_s1
base: deploy/configs/experiments/recipe_10.yaml
output_dir: runs/experiments/recipe_10_random
stages:                         # patched by name: each stage gets its scenario
  stage1:
    scenario: deploy/configs/experiments/scenario_10_random.yaml
  stage2:
    scenario: deploy/configs/experiments/scenario_10_random_stage2.yaml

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
stages:                       # patched by name: their scenarios changed
  stage1:
    scenario: deploy/configs/experiments/scenario_10_random_radius_perception_0.6.yaml
  stage2:
    scenario: deploy/configs/experiments/scenario_10_random_radius_collision_0.6_perception_0.6.yaml

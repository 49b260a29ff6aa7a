# Experiment (docs/RESULTS.md section 34d): section 17a's first stage (random
# arenas with 8-10 robots, radii observed, perception 0.6 m; 600k env steps,
# continue mode, M = 2e-5, the slot guard) with 9 neighbour slots:
#   build/learner/mact_train -c deploy/configs/experiments/train_10_random_radius_perception_0.6_neighbours_9.yaml -s 1 \
#     -o runs/experiments/train_10_random_radius_perception_0.6_neighbours_9_s1
# Evaluate on experiments/heldout_layouts_radius_perception_0.6_neighbours_9.yaml and
# experiments/scenario_10_radius_perception_0.6_neighbours_9.yaml.
base: deploy/configs/reference_10.yaml
output_dir: runs/experiments/train_10_random_radius_perception_0.6_neighbours_9
select_policy:
  validation_episodes: 50
stages:
  - name: stage1
    scenario: deploy/configs/experiments/scenario_10_random_radius_perception_0.6_neighbours_9.yaml  # EXPERIMENT
    env_steps: 600000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0

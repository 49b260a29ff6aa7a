# Experiment (docs/RESULTS.md section 34): section 17a's first stage (random
# arenas with 8-10 robots, radii observed, perception 0.6 m; 600k env steps,
# M = 2e-5, the slot guard) trained in stop mode with a terminal arrival worth
# continue mode's value: arrived robots park as static obstacles, as they do
# in evaluation, instead of staying pushable (continue mode). One stage:
#   build/learner/mact_train -c deploy/configs/experiments/train_10_random_radius_perception_0.6_park.yaml -s 1 \
#     -o runs/experiments/train_10_random_radius_perception_0.6_park_s1
# Evaluate on experiments/heldout_layouts_radius_perception_0.6.yaml and
# experiments/scenario_10_radius_perception_0.6.yaml.
base: deploy/configs/reference_10.yaml
output_dir: runs/experiments/train_10_random_radius_perception_0.6_park
select_policy:
  validation_episodes: 50
stages:
  - name: stage1
    scenario: deploy/configs/experiments/scenario_10_random_radius_perception_0.6_park.yaml  # EXPERIMENT
    train_arrival_mode: stop    # EXPERIMENT (section 17a: continue)
    env_steps: 600000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0

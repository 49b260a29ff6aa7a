# Experiment scenario (docs/RESULTS.md section 34): ..._park_collision_0.6_bonus_20.yaml
# with an arrival worth 50.
base: deploy/configs/experiments/scenario_10_random_radius_perception_0.6_park_collision_0.6_bonus_20.yaml
reward:
  terminal_arrival_bonus: 49.95  # EXPERIMENT

# Experiment scenario (docs/RESULTS.md section 34): ..._park_collision_0.6_bonus_20.yaml
# with a contact that costs -1 (more than two steps of the best progress).
base: deploy/configs/experiments/scenario_10_random_radius_perception_0.6_park_collision_0.6_bonus_20.yaml
reward:
  c_collision: -1.0             # EXPERIMENT (the park scenarios: -0.6)

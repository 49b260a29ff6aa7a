# Experiment scenario (docs/RESULTS.md section 16): scenario_10_random_radius_proximity.yaml
# with the proximity cost on the other robots only (section 7's cylinder term
# made a detour around a cylinder a local optimum).
base: deploy/configs/experiments/scenario_10_random_radius_proximity.yaml
reward:
  proximity_obstacles: false  # EXPERIMENT

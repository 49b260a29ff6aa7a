# The paper's layout of scenario_10_radius_perception_0.6.yaml observed with
# 9 neighbour slots (docs/RESULTS.md section 34d).
base: deploy/configs/experiments/scenario_10_radius_perception_0.6.yaml
observation:
  max_neighbours: 9           # EXPERIMENT (default 6)

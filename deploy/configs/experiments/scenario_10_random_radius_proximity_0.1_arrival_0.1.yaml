# Experiment scenario (docs/RESULTS.md section 16): scenario_10_random_radius_proximity.yaml
# with half its proximity cost and twice the paper's arrival reward (continue
# mode: paid on every step inside the arrival radius), against the robots
# that stopped short with the full cost.
base: deploy/configs/experiments/scenario_10_random_radius_proximity.yaml
reward:
  c_proximity: -0.1           # EXPERIMENT
  r_arrival: 0.1              # EXPERIMENT: the paper (default) uses 0.05

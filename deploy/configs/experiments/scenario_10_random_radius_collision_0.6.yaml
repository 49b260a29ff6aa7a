# Experiment scenario (docs/RESULTS.md section 15): scenario_10_random_radius.yaml
# with section 14c's milder contact cost (c_collision -0.6, continue mode).
base: deploy/configs/experiments/scenario_10_random_radius.yaml
reward:
  c_collision: -0.6           # EXPERIMENT: the paper (default) uses -0.35

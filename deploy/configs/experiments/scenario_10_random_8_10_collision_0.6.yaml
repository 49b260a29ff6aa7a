# Experiment scenario (docs/RESULTS.md section 16): scenario_10_random_8_10.yaml
# with section 6b's contact cost.
base: deploy/configs/experiments/scenario_10_random_8_10.yaml
reward:
  c_collision: -0.6           # EXPERIMENT: the paper (default) uses -0.35

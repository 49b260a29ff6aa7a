# Experiment (docs/RESULTS.md 6d): 6a and 6b together, a tolerance that binds (M = 2e-5,
# train_10_tolerance_2e-5.yaml) and c_collision = -0.6 (scenario_10_collision_0.6.yaml).
# Changes the scenario only; everything else is train_10_tolerance_2e-5.yaml.
base: deploy/configs/experiments/train_10_tolerance_2e-5.yaml
scenario: deploy/configs/experiments/scenario_10_collision_0.6.yaml  # EXPERIMENT: c_collision -0.6 (6b)
output_dir: runs/experiments/train_10_tolerance_2e-5_collision_0.6

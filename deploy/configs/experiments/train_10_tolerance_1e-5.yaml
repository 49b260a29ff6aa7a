# Experiment (docs/RESULTS.md section 7d): train_10_tolerance_2e-5.yaml with a
# tighter tolerance, M = 1e-5 (half of 6a's), the solver's learning rate scaled
# the same way (learning_rate * M = 1e-3, the reference's relative step).
# Changes beta_solver only; everything else (600k env steps) is train_10_tolerance_2e-5.yaml.
base: deploy/configs/experiments/train_10_tolerance_2e-5.yaml
output_dir: runs/experiments/train_10_tolerance_1e-5
beta_solver:
  tolerance: 1.0e-5           # EXPERIMENT: M; the reference (default) uses 0.1, train_10_tolerance_2e-5.yaml 2e-5
  learning_rate: 100.0        # EXPERIMENT: step on log beta per unit of (E - M); default 0.01

# Experiment (docs/RESULTS.md): the reference configuration with a tolerance M that binds,
# and 600k env steps. With M = 0.1 (the reference) the measured energy (1e-5..1e-3) never comes
# near M and beta stays at 1. M = 1e-4 did not bind either (the 128 x 128
# energy model measured 1e-5..1e-4 at beta 1; docs/RESULTS.md); here M = 2e-5
# (0.1 / 5000), below the measured range, and the solver's learning rate
# times 5000 so that the relative step is the reference's (learning_rate * M = 1e-3).
# Changes env_steps and beta_solver; everything else is deploy/configs/reference_10.yaml.
base: deploy/configs/reference_10.yaml
env_steps: 600000             # EXPERIMENT: one env step = one step of one arena (10 agent transitions); reference 300k
output_dir: runs/experiments/train_10_tolerance_2e-5
beta_solver:
  tolerance: 2.0e-5           # EXPERIMENT: M; the reference (default) uses 0.1
  learning_rate: 50.0         # EXPERIMENT: step on log beta per unit of (E - M); default 0.01

# Experiment (docs/RESULTS.md section 14b): the default recipe (train_10.yaml)
# with the relative tolerance rho = 0.5 in both stages in place of the hand-found
# absolute M (2e-5, then 3e-6):
#   build/learner/mact_train -c deploy/configs/experiments/train_10_relative_tolerance_0.5.yaml -s 1 \
#     -o runs/experiments/train_10_relative_tolerance_0.5_s1
# The stages are patched by name, each with rho (their absolute tolerance and
# learning_rate stay in the effective config, unused while rho is set).
# Its second stage's actor learns at train_10.yaml's 5e-5 (since RESULTS 21; section 14b's
# runs had 3e-4, the default then).
base: deploy/configs/train_10.yaml
output_dir: runs/experiments/train_10_relative_tolerance_0.5
stages:
  stage1:
    beta_solver:
      relative_tolerance: 0.5     # EXPERIMENT: M = rho x E[energy] of uniform mixes
  stage2:
    beta_solver:
      relative_tolerance: 0.5     # EXPERIMENT

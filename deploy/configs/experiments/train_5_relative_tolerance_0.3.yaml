# Experiment (docs/RESULTS.md section 14b): the 5-agent recipe (train_5.yaml)
# with the relative tolerance rho = 0.3 in both stages in place of the
# hand-found absolute M (2e-5, then 3e-6), as train_10_relative_tolerance_0.3.yaml
# does for 10 agents. Its first stage is that config's first stage key for key
# (both on the 10-agent scenario; checked by learner_training_stages_test), so
# a finished 10-agent stage-1 folder can stand in for it:
#   build/learner/mact_train -c deploy/configs/experiments/train_5_relative_tolerance_0.3.yaml -s 1 \
#     -o runs/experiments/train_5_relative_tolerance_0.3_s1
# The stages are patched by name, each with rho (their absolute tolerance and
# learning_rate stay in the effective config, unused while rho is set).
# Its second stage's actor learns at train_5.yaml's 5e-5 (since RESULTS 21; section 14b/15b's
# runs had 3e-4, the default then).
base: deploy/configs/train_5.yaml
output_dir: runs/experiments/train_5_relative_tolerance_0.3
stages:
  stage1:
    beta_solver:
      relative_tolerance: 0.3     # EXPERIMENT: M = rho x E[energy] of uniform mixes
  stage2:
    beta_solver:
      relative_tolerance: 0.3     # EXPERIMENT

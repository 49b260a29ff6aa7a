# Experiment (docs/RESULTS.md section 14b): the default recipe (train_10.yaml)
# with the relative tolerance rho = 0.5 in both stages in place of the hand-found
# absolute M (2e-5, then 3e-6):
#   build/learner/mact_train -c deploy/configs/experiments/train_10_relative_tolerance_0.5.yaml -s 1 \
#     -o runs/experiments/train_10_relative_tolerance_0.5_s1
# A list replaces the base's: both stages restated, each with rho.
base: deploy/configs/train_10.yaml
output_dir: runs/experiments/train_10_relative_tolerance_0.5
stages:
  - name: stage1
    env_steps: 300000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      relative_tolerance: 0.5     # EXPERIMENT: M = rho x E[energy] of uniform mixes
  - name: stage2
    scenario: deploy/configs/experiments/scenario_10_stage2.yaml
    train_arrival_mode: stop
    env_steps: 150000
    warmup_env_steps: 0
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      relative_tolerance: 0.5     # EXPERIMENT
    sac:
      actor_learning_rate: 5.0e-5  # as train_10.yaml's second stage (since RESULTS 21; section 14b's runs had 3e-4, the default then)

# Experiment (docs/RESULTS.md section 14b): the 5-agent recipe (train_5.yaml)
# with the relative tolerance rho = 0.3 in both stages in place of the
# hand-found absolute M (2e-5, then 3e-6), as train_10_relative_tolerance_0.3.yaml
# does for 10 agents. Its first stage is that config's first stage key for key
# (both on the 10-agent scenario; checked by learner_training_stages_test), so
# a finished 10-agent stage-1 folder can stand in for it:
#   build/learner/mact_train -c deploy/configs/experiments/train_5_relative_tolerance_0.3.yaml -s 1 \
#     -o runs/experiments/train_5_relative_tolerance_0.3_s1
# A list replaces the base's: both stages restated, each with rho.
base: deploy/configs/train_5.yaml
output_dir: runs/experiments/train_5_relative_tolerance_0.3
stages:
  - name: stage1
    scenario: deploy/configs/scenario_10.yaml
    env_steps: 300000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      relative_tolerance: 0.3     # EXPERIMENT: M = rho x E[energy] of uniform mixes
  - name: stage2
    scenario: deploy/configs/experiments/scenario_5_stage2.yaml
    train_arrival_mode: stop
    env_steps: 150000
    warmup_env_steps: 0
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      relative_tolerance: 0.3     # EXPERIMENT
    sac:
      actor_learning_rate: 5.0e-5  # as train_5.yaml's second stage (since RESULTS 21; section 14b/15b's runs had 3e-4, the default then)

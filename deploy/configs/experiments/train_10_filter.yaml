# Experiment (docs/RESULTS.md section 18): the default recipe
# (deploy/configs/train_10.yaml, both stages, the paper's fixed layout) with
# the safety filter on in both stages (the filter is part of the dynamics the
# policy learns; evaluate with it on, experiments/scenario_10_filter.yaml):
#   build/learner/mact_train -c deploy/configs/experiments/train_10_filter.yaml -s 1 \
#     -o runs/experiments/train_10_filter_s1
base: deploy/configs/train_10.yaml
output_dir: runs/experiments/train_10_filter
stages:                       # a list replaces the base's: both stages restated, their scenarios set
  - name: stage1
    scenario: deploy/configs/experiments/scenario_10_filter.yaml
    env_steps: 300000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0
  - name: stage2
    scenario: deploy/configs/experiments/scenario_10_stage2_filter.yaml
    train_arrival_mode: stop
    env_steps: 150000
    warmup_env_steps: 0
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 3.0e-6
      learning_rate: 300.0
    sac:
      actor_learning_rate: 5.0e-5  # as train_10.yaml's second stage (since RESULTS 21; section 18's runs had 3e-4, the default then)

# Experiment (docs/RESULTS.md section 17c): the default recipe
# (deploy/configs/train_10.yaml, both stages, the paper's fixed layout) with
# section 17a's wider perception (0.6 m, 5 cylinder slots):
#   build/learner/mact_train -c deploy/configs/experiments/train_10_perception_0.6.yaml -s 1 \
#     -o runs/experiments/train_10_perception_0.6_s1
# Evaluate on experiments/scenario_10_perception_0.6.yaml and experiments/heldout_layouts_perception_0.6.yaml.
base: deploy/configs/train_10.yaml
output_dir: runs/experiments/train_10_perception_0.6
stages:                       # a list replaces the base's: both stages restated, their scenarios set
  - name: stage1
    scenario: deploy/configs/experiments/scenario_10_perception_0.6.yaml
    env_steps: 300000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0
  - name: stage2
    scenario: deploy/configs/experiments/scenario_10_stage2_perception_0.6.yaml
    train_arrival_mode: stop
    env_steps: 150000
    warmup_env_steps: 0
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 3.0e-6
      learning_rate: 300.0
    sac:
      actor_learning_rate: 5.0e-5  # as train_10.yaml's second stage (since RESULTS 21; section 17c's runs had 3e-4, the default then)

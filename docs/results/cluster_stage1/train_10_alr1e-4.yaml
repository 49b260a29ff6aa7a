# Probe (docs/RESULTS.md section 22): deploy/configs/train_10.yaml with the first
# stage's actor at 1e-4 (a third of 3e-4). A stage list replaces the base's whole
# list, so both stages are written out; only the line marked PROBE differs.
base: deploy/configs/train_10.yaml
output_dir: runs/probes/train_10_alr1e-4
stages:
  - name: stage1
    env_steps: 300000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0
    sac:
      actor_learning_rate: 1.0e-4   # PROBE (default 3e-4)
  - name: stage2
    scenario: deploy/configs/experiments/scenario_10_stage2.yaml
    train_arrival_mode: stop
    env_steps: 150000
    warmup_env_steps: 0
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 3.0e-6
      learning_rate: 300.0
    sac:
      actor_learning_rate: 5.0e-5

# Probe (issue 11, session 17): the cluster recipe with a third stage between
# the two: 100k more env steps of the first stage's reward with the actor at
# 1e-4 (a third), so that the first stage's oscillating policy settles before
# the contact cost. Stage lists replace the whole list (snap16 binaries).
base: deploy/configs/train_10_cluster.yaml
output_dir: runs/train_10_cluster_cool
stages:
  - name: stage1
    env_steps: 300000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0
  - name: cool
    env_steps: 100000
    warmup_env_steps: 0
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0
    sac:
      actor_learning_rate: 1.0e-4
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

# Probe (issue 11, session 17): the cluster recipe with a second stage of 300k
# env steps instead of 150k (from weak first-stage ends the stage recovers slowly).
# Stage lists replace the whole list, so both stages are written out.
base: deploy/configs/train_10_cluster.yaml
output_dir: runs/train_10_cluster_s2_300k
stages:
  - name: stage1
    env_steps: 300000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0
  - name: stage2
    scenario: deploy/configs/experiments/scenario_10_stage2.yaml
    train_arrival_mode: stop
    env_steps: 300000           # PROBE
    warmup_env_steps: 0
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 3.0e-6
      learning_rate: 300.0
    sac:
      actor_learning_rate: 5.0e-5

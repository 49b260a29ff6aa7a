# Probe (issue 11, session 17): the cluster recipe with beta held at or above
# 0.4 in the second stage (the cluster's stage-2 beta fell to 0.17-0.33 on the
# seeds whose second stage did not recover; one process's stays ~0.66).
# Stage lists replace the whole list, so both stages are written out.
base: deploy/configs/train_10_cluster.yaml
output_dir: runs/train_10_cluster_betamin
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
    env_steps: 150000
    warmup_env_steps: 0
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 3.0e-6
      learning_rate: 300.0
      beta_min: 0.4             # PROBE
    sac:
      actor_learning_rate: 5.0e-5

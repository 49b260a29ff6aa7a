# Probe (docs/RESULTS.md section 23): the cluster's recipe (train_10_cluster.yaml)
# with its second stage started from the first stage's best state on the
# validation seeds (checkpoint_best.bin) instead of its last. A stage list
# replaces the base's whole list, so both stages are restated; they differ from
# train_10_cluster.yaml's only in the line marked PROBE.
base: deploy/configs/train_10_cluster.yaml
output_dir: runs/probes/train_10_cluster_best_start
stages:
  - name: stage1
    env_steps: 300000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0
    sac:
      actor_learning_rate: 1.0e-4
  - name: stage2
    start_from: best                                                     # PROBE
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

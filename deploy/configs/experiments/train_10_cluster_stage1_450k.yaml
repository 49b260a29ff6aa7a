# Experiment (docs/RESULTS.md section 24): the cluster's recipe of
# sections 22-26 (experiments/train_10_cluster_actor_1e-4.yaml) with a first stage of 450k env steps instead of 300k.
# On the cluster the first stage's contact falls more slowly than in one
# process (validation danger 4.4-7.3% at 300k on six seeds against 0.6-3.3%
# in one process; RESULTS 23), and second stages collapse from such starts;
# the cluster finishes both stages in ~750 s, well inside issue 12's 20
# minutes. A stage list replaces the base's whole list, so both stages are
# restated; they differ from train_10_cluster_actor_1e-4.yaml's only in the line marked.
base: deploy/configs/experiments/train_10_cluster_actor_1e-4.yaml
output_dir: runs/experiments/train_10_cluster_stage1_450k
stages:
  - name: stage1
    env_steps: 450000                                                   # EXPERIMENT (300000)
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

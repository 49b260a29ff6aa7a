# Experiment (docs/RESULTS.md section 25): the cluster's recipe of
# sections 22-26 (experiments/train_10_cluster_actor_1e-4.yaml) with the first stage's collision cost at the second
# stage's -1.0 instead of the paper's -0.35 (scenario_10_collision_1.yaml).
# On the cluster the first stage often ends with 5-9% danger and the second
# stage (contact cost, stop mode) then collapses (RESULTS 19-25); a first
# stage that already pays for contact may end with less. A stage list replaces
# the base's whole list, so both stages are restated; they differ from
# train_10_cluster_actor_1e-4.yaml's only in the line marked.
base: deploy/configs/experiments/train_10_cluster_actor_1e-4.yaml
output_dir: runs/experiments/train_10_cluster_stage1_collision_1
stages:
  - name: stage1
    scenario: deploy/configs/experiments/scenario_10_collision_1.yaml   # EXPERIMENT (scenario_10.yaml)
    env_steps: 300000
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

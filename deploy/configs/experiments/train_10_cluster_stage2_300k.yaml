# Experiment (docs/RESULTS.md section 25): the cluster's recipe of
# sections 22-26 (experiments/train_10_cluster_actor_1e-4.yaml) with a second stage of 300k env steps instead of
# 150k, as Table 1's recipe had (experiments/recipe_10.yaml: 600k + 300k).
# With the learner's update on two threads the README's command takes ~10
# minutes, and its second stages on seeds 20 and 22 ended at 94% success with
# the curve still rising. A stage list replaces the base's whole list, so
# both stages are restated; they differ from train_10_cluster_actor_1e-4.yaml's only in
# the line marked.
base: deploy/configs/experiments/train_10_cluster_actor_1e-4.yaml
output_dir: runs/experiments/train_10_cluster_stage2_300k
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
    scenario: deploy/configs/experiments/scenario_10_stage2.yaml
    train_arrival_mode: stop
    env_steps: 300000                                                   # EXPERIMENT (150000)
    warmup_env_steps: 0
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 3.0e-6
      learning_rate: 300.0
    sac:
      actor_learning_rate: 5.0e-5

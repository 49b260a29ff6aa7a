# The local cluster's recipe until docs/RESULTS.md section 27 (sections 22-26):
# train_10.yaml's stages with the first stage's actor at 1e-4 instead of 3e-4,
# on the service's default hand-over (50-step chunks, staging mark 256, rate
# band 500: the actors' policy ~23 versions old). Inside issue 12's target on
# twelve of twenty-seven runs. Run: experiments/cluster_10_actor_1e-4.yaml.
# A stage list replaces the base's whole list, so both stages are restated;
# they differ from train_10.yaml's only in the line marked EXPERIMENT.
# On train_10.yaml itself, which has no service: block (the service's
# defaults), not on train_10_cluster.yaml.
base: deploy/configs/train_10.yaml
output_dir: runs/experiments/train_10_cluster_actor_1e-4
stages:
  - name: stage1
    env_steps: 300000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0
    sac:
      actor_learning_rate: 1.0e-4  # EXPERIMENT: a third of train_10.yaml's 3e-4 (RESULTS section 22)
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

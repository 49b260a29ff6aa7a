# MACT's measured recipe on 10 agents for the local cluster (the README's first
# command: deploy/configs/cluster_10.yaml points its learner, discriminator and
# actors here). It is train_10.yaml's recipe with one change, the first stage's
# actor at 1e-4 instead of 3e-4 (docs/RESULTS.md section 22):
# on the cluster the actors act with a policy some 35 versions (about 1,700
# updates) older than the learner's, and at 3e-4 the first stage oscillates and
# often ends with much more contact than in one process; at 1e-4 it settles
# more often, not always. In one process (no lag) 1e-4 is worse, so
# train_10.yaml, mact_train's recipe, keeps 3e-4. Runs and figures: RESULTS 22.
#   build/deploy/tools/mact_launch -c deploy/configs/cluster_10.yaml -s 1
# A stage list replaces the base's whole list, so both stages are restated;
# they differ from train_10.yaml's only in the line marked so.
base: deploy/configs/train_10.yaml
output_dir: runs/train_10_cluster
stages:
  - name: stage1
    env_steps: 300000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0
    sac:
      actor_learning_rate: 1.0e-4  # the cluster's change: a third of train_10.yaml's 3e-4 (RESULTS section 22)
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

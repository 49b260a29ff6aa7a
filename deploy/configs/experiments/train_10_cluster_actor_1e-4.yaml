# The local cluster's recipe until docs/RESULTS.md section 27 (sections 22-26):
# train_10.yaml's stages with the first stage's actor at 1e-4 instead of 3e-4,
# on the service's default hand-over (50-step chunks, staging mark 256, rate
# band 500: the actors' policy ~23 versions old). Inside issue 12's target on
# twelve of twenty-seven runs. Run: experiments/cluster_10_actor_1e-4.yaml.
# The stages are patched by name: only the line marked EXPERIMENT changes.
# On train_10.yaml itself, which has no service: block (the service's
# defaults), not on train_10_cluster.yaml.
base: deploy/configs/train_10.yaml
output_dir: runs/experiments/train_10_cluster_actor_1e-4
stages:
  stage1:
    sac:
      actor_learning_rate: 1.0e-4  # EXPERIMENT: a third of train_10.yaml's 3e-4 (RESULTS section 22)

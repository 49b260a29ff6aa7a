# Experiment (docs/RESULTS.md section 24): the cluster's recipe of
# sections 22-26 (experiments/train_10_cluster_actor_1e-4.yaml) with a first stage of 450k env steps instead of 300k.
# On the cluster the first stage's contact falls more slowly than in one
# process (validation danger 4.4-7.3% at 300k on six seeds against 0.6-3.3%
# in one process; RESULTS 23), and second stages collapse from such starts;
# the cluster finishes both stages in ~750 s, well inside issue 12's 20
# minutes. The stages are patched by name: only the line marked changes.
base: deploy/configs/experiments/train_10_cluster_actor_1e-4.yaml
output_dir: runs/experiments/train_10_cluster_stage1_450k
stages:
  stage1:
    env_steps: 450000                                                   # EXPERIMENT (300000)

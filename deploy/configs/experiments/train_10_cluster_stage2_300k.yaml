# Experiment (docs/RESULTS.md section 25): the cluster's recipe of
# sections 22-26 (experiments/train_10_cluster_actor_1e-4.yaml) with a second stage of 300k env steps instead of
# 150k, as Table 1's recipe had (experiments/recipe_10.yaml: 600k + 300k).
# With the learner's update on two threads the README's command takes ~10
# minutes, and its second stages on seeds 20 and 22 ended at 94% success with
# the curve still rising. The stages are patched by name: only the line
# marked changes.
base: deploy/configs/experiments/train_10_cluster_actor_1e-4.yaml
output_dir: runs/experiments/train_10_cluster_stage2_300k
stages:
  stage2:
    env_steps: 300000                                                   # EXPERIMENT (150000)

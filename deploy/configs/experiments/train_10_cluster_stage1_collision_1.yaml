# Experiment (docs/RESULTS.md section 25): the cluster's recipe of
# sections 22-26 (experiments/train_10_cluster_actor_1e-4.yaml) with the first stage's collision cost at the second
# stage's -1.0 instead of the paper's -0.35 (scenario_10_collision_1.yaml).
# On the cluster the first stage often ends with 5-9% danger and the second
# stage (contact cost, stop mode) then collapses (RESULTS 19-25); a first
# stage that already pays for contact may end with less. The stages are
# patched by name: only the line marked changes.
base: deploy/configs/experiments/train_10_cluster_actor_1e-4.yaml
output_dir: runs/experiments/train_10_cluster_stage1_collision_1
stages:
  stage1:
    scenario: deploy/configs/experiments/scenario_10_collision_1.yaml   # EXPERIMENT (scenario_10.yaml)

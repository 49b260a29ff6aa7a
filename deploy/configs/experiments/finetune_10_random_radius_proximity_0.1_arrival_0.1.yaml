# Experiment (docs/RESULTS.md section 16): finetune_10_random_radius_proximity.yaml
# with half the proximity cost and twice the arrival reward.
base: deploy/configs/experiments/finetune_10_random_radius_proximity.yaml
scenario: deploy/configs/experiments/scenario_10_random_radius_proximity_0.1_arrival_0.1.yaml  # EXPERIMENT
output_dir: runs/experiments/finetune_10_random_radius_proximity_0.1_arrival_0.1

# Experiment (docs/RESULTS.md section 16): finetune_10_random_radius_proximity.yaml
# with the proximity cost on the other robots only.
base: deploy/configs/experiments/finetune_10_random_radius_proximity.yaml
scenario: deploy/configs/experiments/scenario_10_random_radius_agents_proximity.yaml  # EXPERIMENT
output_dir: runs/experiments/finetune_10_random_radius_agents_proximity

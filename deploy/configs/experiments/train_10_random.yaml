# MACT on the 10-agent reference configuration, trained on random arenas
# (experiments/scenario_10_random.yaml); evaluate on
# deploy/configs/heldout_layouts.yaml. Everything else is deploy/configs/reference_10.yaml.
base: deploy/configs/reference_10.yaml
scenario: deploy/configs/experiments/scenario_10_random.yaml  # EXPERIMENT: a new random arena every episode
output_dir: runs/experiments/train_10_random

# MACT on the 10-agent recipe, trained on random arenas
# (experiments/scenario_10_random.yaml); evaluate on
# deploy/configs/heldout_layouts.yaml. Everything else is deploy/configs/train_10.yaml.
base: deploy/configs/train_10.yaml
scenario: deploy/configs/experiments/scenario_10_random.yaml
output_dir: runs/train_10_random

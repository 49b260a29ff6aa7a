# Experiment (docs/RESULTS.md): the 5-agent reference configuration trained with a 0.02 m arrival radius
# (evaluate the result with deploy/configs/scenario_5.yaml, 0.03 m).
# Changes the scenario only; everything else is deploy/configs/reference_5.yaml.
base: deploy/configs/reference_5.yaml
scenario: deploy/configs/experiments/scenario_5_train_radius_0.02.yaml  # EXPERIMENT: its in-training evaluation also uses 0.02 m
output_dir: runs/experiments/train_5_train_radius_0.02

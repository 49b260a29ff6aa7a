# Experiment (docs/RESULTS.md section 13): the first stage of MACT's measured
# recipe (train_10_tolerance_2e-5_slot_guard.yaml: 600k env steps, M = 2e-5,
# the slot guard) on a new random arena every episode
# (experiments/scenario_10_random.yaml) instead of the paper's one layout.
# Evaluate on deploy/configs/heldout_layouts.yaml and scenario_10.yaml.
base: deploy/configs/experiments/train_10_tolerance_2e-5_slot_guard.yaml
scenario: deploy/configs/experiments/scenario_10_random.yaml
output_dir: runs/experiments/train_10_random_stage1

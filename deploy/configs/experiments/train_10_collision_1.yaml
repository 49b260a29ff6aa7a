# Experiment (docs/RESULTS.md): the reference configuration with c_collision = -1.0 in
# the scenario (scenario_10_collision_1.yaml). This run was measured with the
# energy model's library default, 256 x 256, kept here; everything else is
# deploy/configs/reference_10.yaml.
base: deploy/configs/reference_10.yaml
scenario: deploy/configs/experiments/scenario_10_collision_1.yaml  # EXPERIMENT: c_collision -1.0
output_dir: runs/experiments/train_10_collision_1
energy_model:
  hidden_sizes: [256, 256]    # as measured (the library default); reference_10.yaml uses 128 x 128

# Experiment (docs/RESULTS.md section 17b, probe): finetune_10_random_radius_perception_0.6.yaml
# with no update until the refilled buffer holds 200k transitions (20k env
# steps of the loaded policy) instead of 5k.
base: deploy/configs/experiments/finetune_10_random_radius_perception_0.6.yaml
output_dir: runs/experiments/finetune_10_random_radius_perception_0.6_learning_starts
learning_starts: 200000       # EXPERIMENT: transitions before the first update (default 5000)

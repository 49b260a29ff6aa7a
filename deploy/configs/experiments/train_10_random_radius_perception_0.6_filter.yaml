# Experiment (docs/RESULTS.md section 18): section 17a's first stage (600k env
# steps, M = 2e-5, the slot guard, random arenas seen 0.6 m with 5 cylinder
# slots) with the safety filter on in training:
#   build/learner/mact_train -c deploy/configs/experiments/train_10_random_radius_perception_0.6_filter.yaml -s 1 \
#     -o runs/experiments/train_10_random_radius_perception_0.6_filter_s1
# Evaluate on experiments/heldout_layouts_radius_perception_0.6_filter.yaml (with
# the filter, as trained) and experiments/heldout_layouts_radius_perception_0.6.yaml.
base: deploy/configs/experiments/train_10_tolerance_2e-5_slot_guard.yaml
scenario: deploy/configs/experiments/scenario_10_random_radius_perception_0.6_filter.yaml
output_dir: runs/experiments/train_10_random_radius_perception_0.6_filter

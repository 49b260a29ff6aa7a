# Evaluation scenario (docs/RESULTS.md section 18): section 17's held-out
# layouts with the wider perception, every action passed through the safety
# filter (common/sim/safety_filter.h) before it is executed.
base: deploy/configs/experiments/heldout_layouts_radius_perception_0.6.yaml
safety_filter:
  enabled: true               # EXPERIMENT

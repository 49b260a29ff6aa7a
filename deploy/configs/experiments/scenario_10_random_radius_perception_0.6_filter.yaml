# Experiment scenario (docs/RESULTS.md section 18): section 17a's random arenas
# (8-10 robots, radii observed, 0.6 m perception, 5 cylinder slots) with every
# action passed through the safety filter (common/sim/safety_filter.h) before
# it is executed, in training as in evaluation: the filter is part of the
# robots' dynamics the policy learns.
base: deploy/configs/experiments/scenario_10_random_radius_perception_0.6.yaml
safety_filter:
  enabled: true               # EXPERIMENT

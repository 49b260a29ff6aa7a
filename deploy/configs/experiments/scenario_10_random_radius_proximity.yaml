# Experiment scenario (docs/RESULTS.md section 16): the random arenas with 8-10
# robots and radii observed, c_collision -0.6 (section 15c's second stage)
# plus section 7a's proximity cost (-0.2 in a 0.04 m band outside each danger
# distance; a cylinder's band follows its radius).
base: deploy/configs/experiments/scenario_10_random_radius_collision_0.6.yaml
reward:
  c_proximity: -0.2           # EXPERIMENT: off in the paper
  proximity_margin: 0.04      # EXPERIMENT

# Experiment scenario (docs/RESULTS.md section 17): section 15c's random arenas
# with 8-10 robots and the cylinders' radii observed
# (scenario_10_random_radius.yaml), perceived farther and with more cylinder
# slots: robots in a 2 x 2 m arena with up to 7 cylinders see a cylinder
# 0.6 m away instead of 0.4 m, and up to 5 of them instead of 3.
base: deploy/configs/experiments/scenario_10_random_radius.yaml
observation:
  perception_range: 0.6       # EXPERIMENT: m (default 0.4)
  max_obstacles: 5            # EXPERIMENT: cylinder slots (default 3); the observation spec changes

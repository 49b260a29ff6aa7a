# Experiment scenario (docs/RESULTS.md section 34d): section 17a's random
# arenas and perception (8-10 robots, radii observed, 0.6 m, 5 cylinder
# slots) with 9 neighbour slots instead of 6: in crowds of 8-10 robots more
# than 6 are often within 0.6 m. The observation spec changes.
base: deploy/configs/experiments/scenario_10_random_radius_perception_0.6.yaml
observation:
  max_neighbours: 9           # EXPERIMENT (default 6)

# Experiment scenario (docs/RESULTS.md section 17): section 15c's second-stage
# reward on random arenas (scenario_10_random_radius_collision_0.6.yaml:
# c_collision -0.6) with section 17's wider perception (0.6 m, 5 cylinder slots).
base: deploy/configs/experiments/scenario_10_random_radius_collision_0.6.yaml
observation:
  perception_range: 0.6       # EXPERIMENT: m (default 0.4)
  max_obstacles: 5            # EXPERIMENT: cylinder slots (default 3)

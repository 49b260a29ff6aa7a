# Experiment scenario (docs/RESULTS.md section 15): the random arenas of
# scenario_10_random.yaml with 8-10 robots per episode (as the held-out
# layouts draw them) and each cylinder's radius in the observation
# (observation.obstacle_radius: ranked by surface, radius in the slot).
# Evaluate its policies on deploy/configs/heldout_layouts_radius.yaml.
base: deploy/configs/experiments/scenario_10_random.yaml
arena:
  random:
    agents: [8, 10]           # EXPERIMENT: robots per episode
observation:
  obstacle_radius: true       # EXPERIMENT: the observation spec changes (dim 58)

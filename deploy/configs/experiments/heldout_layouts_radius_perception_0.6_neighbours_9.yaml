# Held-out layouts of heldout_layouts_radius_perception_0.6.yaml (the same
# arenas, episode for episode) observed with 9 neighbour slots, for policies
# trained on scenario_10_random_radius_perception_0.6_neighbours_9.yaml.
base: deploy/configs/experiments/heldout_layouts_radius_perception_0.6.yaml
observation:
  max_neighbours: 9           # EXPERIMENT (default 6)

# Evaluation scenario (docs/RESULTS.md section 17): the held-out layouts
# observed with radii (deploy/configs/heldout_layouts_radius.yaml, the same
# arenas episode for episode) with section 17's wider perception, for
# policies trained on scenario_10_random_radius_perception_0.6.yaml.
base: deploy/configs/heldout_layouts_radius.yaml
observation:
  perception_range: 0.6       # EXPERIMENT
  max_obstacles: 5            # EXPERIMENT

# Evaluation scenario (docs/RESULTS.md section 17c): the held-out layouts
# (deploy/configs/heldout_layouts.yaml, the same arenas episode for episode)
# with section 17a's perception, for train_10_perception_0.6.yaml's policies.
base: deploy/configs/heldout_layouts.yaml
observation:
  perception_range: 0.6       # EXPERIMENT
  max_obstacles: 5            # EXPERIMENT

# Evaluation scenario (docs/RESULTS.md section 17): the paper's fixed layout
# observed with radii (scenario_10_radius.yaml) and section 17's wider perception.
base: deploy/configs/experiments/scenario_10_radius.yaml
observation:
  perception_range: 0.6       # EXPERIMENT
  max_obstacles: 5            # EXPERIMENT

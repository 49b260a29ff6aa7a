# Experiment scenario (docs/RESULTS.md section 17c): the default recipe's
# second-stage reward (scenario_10_stage2.yaml) with section 17a's perception.
base: deploy/configs/experiments/scenario_10_stage2.yaml
observation:
  perception_range: 0.6       # EXPERIMENT
  max_obstacles: 5            # EXPERIMENT

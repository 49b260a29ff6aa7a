# Evaluation scenario (docs/RESULTS.md section 15): the paper's fixed layout
# (deploy/configs/scenario_10.yaml) observed with each cylinder's radius, for
# policies trained with observation.obstacle_radius.
base: deploy/configs/scenario_10.yaml
observation:
  obstacle_radius: true       # EXPERIMENT

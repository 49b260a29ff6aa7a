# Experiment scenario (docs/RESULTS.md section 17c): the paper's scenario
# (deploy/configs/scenario_10.yaml) perceived as in section 17a: neighbours and
# cylinders up to 0.6 m away, 5 cylinder slots (obs dim 61). Also the
# evaluation scenario of train_10_perception_0.6.yaml's policies.
base: deploy/configs/scenario_10.yaml
observation:
  perception_range: 0.6       # EXPERIMENT: m (default 0.4)
  max_obstacles: 5            # EXPERIMENT: cylinder slots (default 3)

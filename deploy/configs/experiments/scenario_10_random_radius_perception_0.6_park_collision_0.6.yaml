# Experiment scenario (docs/RESULTS.md section 34): the parked arrival of
# scenario_10_random_radius_perception_0.6_park.yaml with a contact that costs
# more than a step's best progress (0.6 against 100 x 0.14 m/s x 0.032 s = 0.45).
base: deploy/configs/experiments/scenario_10_random_radius_perception_0.6_park.yaml
reward:
  c_collision: -0.6             # EXPERIMENT (default -0.35)

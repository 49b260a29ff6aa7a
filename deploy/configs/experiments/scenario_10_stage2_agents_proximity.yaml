# Experiment scenario (docs/RESULTS.md section 7d): the second training stage's
# reward (scenario_10_stage2.yaml: c_collision -1.0, a proximity cost of up to
# -0.2 in a 0.04 m band outside the danger distances, r_arrival 5.0 paid once in
# stop mode) with the proximity cost counting the other agents only, not the
# cylinders (the cylinder band made a detour a local optimum, 7b). Changes
# reward.proximity_obstacles only; everything else is scenario_10_stage2.yaml.
base: deploy/configs/experiments/scenario_10_stage2.yaml
reward:
  proximity_obstacles: false  # EXPERIMENT: agents only (default true)

# Experiment scenario (docs/RESULTS.md section 7): the 10-agent scenario with c_collision = -1.0
# and a proximity cost of up to -0.2 per neighbour or obstacle in a 0.04 m band outside the
# danger distances (agents: 0.12 m -> 0.08 m centre distance; obstacles: 0.19 m -> 0.15 m).
# An overlay on scenario_10_collision_1.yaml (c_collision = -1.0 instead of the paper's
# -0.35, so that a step in danger never pays: progress is at most 0.45 per step): it adds
# the proximity cost (reward.c_proximity, reward.proximity_margin) and changes nothing else.
base: deploy/configs/experiments/scenario_10_collision_1.yaml
reward:
  c_proximity: -0.2         # EXPERIMENT: not in the paper (default 0)
  proximity_margin: 0.04    # EXPERIMENT: m (default 0)

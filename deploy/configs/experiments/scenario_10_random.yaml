# Training scenario with a new random arena every episode (issue 12): 10
# robots, 3-7 cylinders of 0.05-0.15 m radius, starts and goals on the
# circle crossing (with the training jitter), as random pairs or as head-on
# swaps (start and goal at least scenario_10.yaml's min_start_goal_distance,
# 1 m, apart). Everything else is deploy/configs/scenario_10.yaml.
base: deploy/configs/scenario_10.yaml
arena:
  random:
    enabled: true
    obstacles: [3, 7]               # cylinders per episode, inclusive
    obstacle_radius: [0.05, 0.15]   # m, inclusive
    layouts: [circle, pairs, swap]  # drawn uniformly per episode

# Training scenario of the random-arena recipe's second stage (RESULTS section
# 13): the second stage's reward (scenario_10_stage2.yaml) on the random
# arenas of scenario_10_random.yaml.
base: deploy/configs/experiments/scenario_10_stage2.yaml
arena:
  random:
    enabled: true
    obstacles: [3, 7]
    obstacle_radius: [0.05, 0.15]
    layouts: [circle, pairs, swap]

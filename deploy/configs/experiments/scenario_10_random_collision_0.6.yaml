# Experiment scenario (docs/RESULTS.md section 14): the random arenas of
# scenario_10_random.yaml with a milder contact cost than the second stage's
# (c_collision -0.6, the probe of section 6, instead of -1.0 and a proximity
# cost), the paper's arrival reward (continue mode): a second stage for random
# arenas that should not teach the robots to stop short (section 13).
base: deploy/configs/experiments/scenario_10_random.yaml
reward:
  c_collision: -0.6         # EXPERIMENT: the paper (default) uses -0.35

# Experiment scenario (docs/RESULTS.md section 16): section 13's random arenas
# (scenario_10_random.yaml) with 8-10 robots per episode, as the held-out
# layouts draw them; the paper's observation (no radii).
base: deploy/configs/experiments/scenario_10_random.yaml
arena:
  random:
    agents: [8, 10]           # EXPERIMENT: robots per episode

# Experiment scenario (docs/RESULTS.md section 34): section 17a's random arenas
# (8-10 robots, each cylinder's radius observed, perception 0.6 m, 5 cylinder
# slots) for training in stop mode: an arrived robot parks as a static
# obstacle, as in evaluation, and its terminal arrival step pays
# r_arrival * gamma / (1 - gamma) more (0.05 * 0.99 / 0.01 = 4.95), what
# continue mode pays for staying inside the radius.
base: deploy/configs/experiments/scenario_10_random_radius_perception_0.6.yaml
reward:
  terminal_arrival_bonus: 4.95  # EXPERIMENT (default 0)

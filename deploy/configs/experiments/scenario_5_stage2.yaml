# Experiment scenario (docs/RESULTS.md section 7): the 5-agent scenario with the
# second stage's reward of scenario_10_stage2.yaml: c_collision -1.0, a proximity
# cost of up to -0.2 in a 0.04 m band outside the danger distances, and
# r_arrival 5.0 paid once (training in stop mode).
# Changes these four reward keys; everything else is deploy/configs/scenario_5.yaml
# (read strictly by mact::common::load_scenario_config: an unknown key is an error).
# The second stage of deploy/configs/train_5.yaml.
base: deploy/configs/scenario_5.yaml
reward:
  r_arrival: 5.0            # EXPERIMENT: the paper (default) uses 0.05 on every step inside; trained in
                            # stop mode (arrival terminal) this is paid once: 0.05 / (1 - gamma) = 5
  c_collision: -1.0         # EXPERIMENT: per collision; the paper (default) uses -0.35
  c_proximity: -0.2         # EXPERIMENT: not in the paper (default 0)
  proximity_margin: 0.04    # EXPERIMENT: m (default 0)

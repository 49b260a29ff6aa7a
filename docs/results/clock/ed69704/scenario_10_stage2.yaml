# Experiment scenario (docs/RESULTS.md section 7): the second training stage's
# reward. c_collision = -1.0 (a step in danger never pays: progress is at most
# 0.45 per step); a proximity cost of up to -0.2 per neighbour or obstacle in a
# 0.04 m band outside the danger distances; and, for training in stop mode
# (arrival ends the agent's episode, as in evaluation), r_arrival = 5.0 paid
# once, the discounted value of the paper's 0.05 per step inside the radius.
# Changes these four reward keys; everything else is deploy/configs/scenario_10.yaml
# (read strictly by mact::common::load_scenario_config: an unknown key is an error).
# The second stage of the default recipes (deploy/configs/train_10.yaml, recipe_10.yaml).
base: /work/runs/s24/ed/scenario_10.yaml
reward:
  r_arrival: 5.0            # EXPERIMENT: the paper (default) uses 0.05 on every step inside; trained in
                            # stop mode (arrival terminal) this is paid once: 0.05 / (1 - gamma) = 5
  c_collision: -1.0         # EXPERIMENT: per collision; the paper (default) uses -0.35
  c_proximity: -0.2         # EXPERIMENT: not in the paper (default 0)
  proximity_margin: 0.04    # EXPERIMENT: m (default 0)

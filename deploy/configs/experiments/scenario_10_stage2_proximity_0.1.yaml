# Probe (docs/RESULTS.md section 7c): scenario_10_stage2.yaml with c_proximity: -0.1.
# The second training stage's reward (c_collision -1.0, a proximity cost in a
# 0.04 m band outside the danger distances, r_arrival 5.0 paid once in stop
# mode) with a proximity cost of up to -0.1 instead of -0.2. Changes
# reward.c_proximity only; everything else is scenario_10_stage2.yaml.
base: deploy/configs/experiments/scenario_10_stage2.yaml
reward:
  c_proximity: -0.1         # EXPERIMENT: not in the paper (default 0; scenario_10_stage2.yaml -0.2)

# Probe (docs/RESULTS.md section 7c): scenario_10_stage2.yaml with proximity_margin: 0.02.
# The second training stage's reward (c_collision -1.0, a proximity cost of up to
# -0.2 outside the danger distances, r_arrival 5.0 paid once in stop mode) with
# a 0.02 m proximity band instead of 0.04 m. Changes reward.proximity_margin
# only; everything else is scenario_10_stage2.yaml.
base: deploy/configs/experiments/scenario_10_stage2.yaml
reward:
  proximity_margin: 0.02    # EXPERIMENT: m (default 0; scenario_10_stage2.yaml 0.04)

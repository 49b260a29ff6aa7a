# Experiment scenario (docs/RESULTS.md): the 10-agent scenario with c_collision = -0.6
# instead of the paper's -0.35, so that a step in danger never pays (progress is at most 0.45 per step) by a margin of 0.15, milder than -1.0.
# Changes reward.c_collision only; everything else is deploy/configs/scenario_10.yaml
# (read strictly by mact::common::load_scenario_config: an unknown key is an error).
base: deploy/configs/scenario_10.yaml
reward:
  c_collision: -0.6         # EXPERIMENT: per collision; the paper (default) uses -0.35

# Evaluation scenario (docs/RESULTS.md section 18): the paper's 10-agent
# scenario (scenario_10.yaml) with every action passed through the safety
# filter (common/sim/safety_filter.h) before it is executed.
base: deploy/configs/scenario_10.yaml
safety_filter:
  enabled: true               # EXPERIMENT

# Experiment scenario (docs/RESULTS.md section 18): the default recipe's
# second-stage scenario (scenario_10_stage2.yaml: contact cost, arrival paid
# once) with every action passed through the safety filter before it is executed.
base: deploy/configs/experiments/scenario_10_stage2.yaml
safety_filter:
  enabled: true               # EXPERIMENT

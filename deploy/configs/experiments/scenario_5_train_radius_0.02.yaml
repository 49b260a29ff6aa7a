# Experiment scenario (docs/RESULTS.md): the 5-agent scenario with the arrival
# radius 0.02 m instead of 0.03 m, for TRAINING only (r_arrival is paid inside
# 2 cm), so that a policy that parks just outside its training radius still
# ends inside the 3 cm of the evaluation. Evaluate with scenario_5.yaml.
# Changes episode.arrival_radius only; everything else is deploy/configs/scenario_5.yaml
# (read strictly by mact::common::load_scenario_config: an unknown key is an error).
base: deploy/configs/scenario_5.yaml
episode:
  arrival_radius: 0.02       # EXPERIMENT: m; the paper (default, evaluation) uses 0.03

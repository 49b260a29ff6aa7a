# Experiment scenario: 2 agents, no obstacles (the arrival-mode experiment of docs/RESULTS.md).
# Changes agents.num_agents and arena.obstacles (a list replaces the base's:
# none); everything else is deploy/configs/scenario_10.yaml (read strictly by
# mact::common::load_scenario_config: an unknown key is an error).
base: deploy/configs/scenario_10.yaml
arena:
  obstacles: []             # EXPERIMENT: no cylinders (default: the 5-cylinder crossing layout)
agents:
  num_agents: 2             # EXPERIMENT: N robots (default 10)

# Experiment (docs/RESULTS.md): the reference configuration with c_collision = -0.6 in
# the scenario (scenario_10_collision_0.6.yaml) and 600k env steps. Everything
# else is deploy/configs/reference_10.yaml.
base: deploy/configs/reference_10.yaml
scenario: deploy/configs/experiments/scenario_10_collision_0.6.yaml  # EXPERIMENT: c_collision -0.6
env_steps: 600000             # EXPERIMENT: one env step = one step of one arena (10 agent transitions); reference 300k
output_dir: runs/experiments/train_10_collision_0.6

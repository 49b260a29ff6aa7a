# Arrival-mode experiment (docs/RESULTS.md): SAC, 2 agents, no obstacles,
# training arenas in continue mode (reference_10.yaml's train_arrival_mode);
# evaluation is always in stop mode.
# A small, fast run: the keys below change deploy/configs/reference_10.yaml
# (algorithm, scenario, seed, budget, arenas, buffer, schedule); everything else
# is that file. train_2_stop.yaml is this file in stop mode.
base: deploy/configs/reference_10.yaml
algorithm: sac                # EXPERIMENT: reference mact
scenario: deploy/configs/experiments/scenario_2_empty.yaml  # EXPERIMENT: 2 agents, no obstacles
seed: 7                       # EXPERIMENT: reference 1
env_steps: 60000              # EXPERIMENT: reference 300000
num_arenas: 8                 # EXPERIMENT: reference 4
learning_starts: 2000         # EXPERIMENT: reference 5000
updates_per_env_step: 0.5     # EXPERIMENT: reference 1.0
eval_every: 5000              # EXPERIMENT: reference 10000
buffer_capacity: 200000       # EXPERIMENT: reference 1000000
output_dir: runs/experiments/train_2_continue
energy_model:
  hidden_sizes: [256, 256]    # as measured (the library default; algorithm sac builds it, never trains it)

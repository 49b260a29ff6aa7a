# Arrival-mode experiment (docs/RESULTS.md): SAC, 2 agents, no obstacles,
# training arenas in continue mode; evaluation is always in stop mode.
algorithm: sac
scenario: deploy/configs/experiments/scenario_2_empty.yaml
train_arrival_mode: continue
seed: 7
env_steps: 60000
num_arenas: 8
warmup_env_steps: 2000
learning_starts: 2000
updates_per_env_step: 0.5
eval_every: 5000
eval_episodes: 20
buffer_capacity: 200000
output_dir: runs/experiments/train_2_continue
sac:
  hidden_sizes: [128, 128]

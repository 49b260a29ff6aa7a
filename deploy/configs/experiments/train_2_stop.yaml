# Arrival-mode experiment (docs/RESULTS.md): SAC, 2 agents, no obstacles,
# training arenas in stop mode; evaluation is always in stop mode.
# Changes train_arrival_mode only; everything else is train_2_continue.yaml.
base: deploy/configs/experiments/train_2_continue.yaml
train_arrival_mode: stop      # EXPERIMENT: arrival ends the agent's episode (terminal); train_2_continue.yaml continue
output_dir: runs/experiments/train_2_stop

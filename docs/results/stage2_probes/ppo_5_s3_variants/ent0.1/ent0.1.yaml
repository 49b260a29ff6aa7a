# Experiment (docs/RESULTS.md section 7b): PPO's second training stage on the
# 5-agent scenario, as finetune_5_stage2.yaml for SAC / MACT: starts from the
# checkpoint of a 600k-env-step PPO first stage on 10 agents and trains 150k
# more env steps with scenario_5_stage2.yaml's reward in stop mode. Pick the
# start with --init-checkpoint.
algorithm: ppo                # selects the PPO trainer in mact_train
scenario: deploy/configs/experiments/scenario_5_stage2.yaml
init_checkpoint: runs/long/10_ppo_s1/checkpoint.bin
train_arrival_mode: stop      # arrival ends the agent's episode (terminal), as in evaluation
seed: 1
env_steps: 150000             # one env step = one step of one arena (5 agent transitions)
num_arenas: 4
n_steps: 256                  # steps of every arena per rollout: 256 x 4 x 10 = 10240 samples per update
eval_every: 10000             # env steps
eval_episodes: 20             # fixed evaluation seeds, never used in training
progress_seconds: 10
output_dir: runs/stage2/5_ppo_s1
ppo:
  hidden_sizes: [128, 128]    # policy (tanh-Gaussian, state-independent log_std); as the SAC configs
  value_hidden_sizes: [128, 128]
  learning_rate: 3.0e-4       # Adam, both networks
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2             # surrogate clip eps
  value_clip_range: 0.0       # 0 = unclipped value loss (SB3 default)
  entropy_coef: 0.1
  value_coef: 0.5
  max_grad_norm: 0.5          # per network
  epochs: 10                  # passes over each rollout
  minibatch_size: 512
  log_std_init: 0.0           # pre-squash std 1 at the start
  normalize_advantages: true

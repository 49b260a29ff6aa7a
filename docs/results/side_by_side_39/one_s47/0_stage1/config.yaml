# The effective config of stage 1 of 2 ('stage1') of deploy/configs/train_10.yaml,
# written by mact_train; runs this stage alone: mact_train -c /work/runs/s27/one_s47/0_stage1/config.yaml
algorithm: mact
scenario: deploy/configs/scenario_10.yaml
train_arrival_mode: continue
seed: 47
env_steps: 300000
num_arenas: 4
warmup_env_steps: 2000
updates_per_env_step: 1.0
learning_starts: 5000
eval_every: 10000
eval_episodes: 20
buffer_capacity: 1000000
discriminator_every: 4
progress_seconds: 10
output_dir: /work/runs/s27/one_s47/0_stage1
sac:
  hidden_sizes: [128, 128]
  actor_learning_rate: 3.0e-4
  critic_learning_rate: 3.0e-4
  alpha_learning_rate: 3.0e-4
  gamma: 0.99
  tau: 0.005
  batch_size: 256
  initial_alpha: 1.0
mixup:
  enabled: true
  initial_beta: 1.0
  adapt_beta: true
  max_slot_jump: 0.25
energy_model:
  hidden_sizes: [128, 128]
select_policy:
  validation_episodes: 50
beta_solver:
  tolerance: 2.0e-5
  learning_rate: 50.0

# The effective config of stage 2 of 2 ('stage2') of deploy/configs/train_10.yaml,
# written by mact_train; runs this stage alone: mact_train -c /work/runs/s27/one_s45/1_stage2/config.yaml
algorithm: mact
scenario: deploy/configs/experiments/scenario_10_stage2.yaml
train_arrival_mode: stop
seed: 45
env_steps: 150000
num_arenas: 4
warmup_env_steps: 0
updates_per_env_step: 1.0
learning_starts: 5000
eval_every: 10000
eval_episodes: 20
buffer_capacity: 1000000
discriminator_every: 4
progress_seconds: 10
output_dir: /work/runs/s27/one_s45/1_stage2
sac:
  hidden_sizes: [128, 128]
  actor_learning_rate: 5.0e-5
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
  tolerance: 3.0e-6
  learning_rate: 300.0
init_checkpoint: /work/runs/s27/one_s45/0_stage1/checkpoint.bin

# Experiment (docs/RESULTS.md section 7d): train_10_tolerance_2e-5.yaml with a
# tighter tolerance, M = 1e-5 (half of 6a's), the solver's learning rate scaled
# the same way (learning_rate * M = 1e-3, the reference's relative step).
algorithm: mact               # sac | mact
scenario: deploy/configs/scenario_10.yaml
train_arrival_mode: continue  # training arenas: continue (eq. 5, r_arrival every step inside) | stop
seed: 1
env_steps: 600000             # one env step = one step of one arena (10 agent transitions)
num_arenas: 4
warmup_env_steps: 2000        # uniform random actions first
updates_per_env_step: 1.0     # SAC gradient steps per env step
learning_starts: 5000         # transitions in the buffer before the first update
eval_every: 10000             # env steps
eval_episodes: 20             # fixed evaluation seeds, never used in training
buffer_capacity: 1000000      # transitions
discriminator_every: 4        # SAC updates per energy-model step and beta step
progress_seconds: 10
output_dir: runs/experiments/train_10_tolerance_1e-5
sac:
  hidden_sizes: [128, 128]     # measured: 128 trains ~3x faster per update than 256 (docs/BENCHMARKS.md)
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
energy_model:
  # The discriminator's f(s,a) -> (s', r, d); the library default is the
  # reference's 256 x 256. 128 x 128 makes MACT 1.2x faster per env step and,
  # while beta stays at its bound of 1 (the measured energy is far below
  # beta_solver.tolerance; docs/RESULTS.md), trains bit-identical policies:
  # the learner's random draws do not depend on the energy model's width.
  hidden_sizes: [128, 128]
beta_solver:
  tolerance: 1.0e-5           # EXPERIMENT: M; the reference (default) uses 0.1
  learning_rate: 100.0        # EXPERIMENT: step on log beta per unit of (E - M); default 0.01

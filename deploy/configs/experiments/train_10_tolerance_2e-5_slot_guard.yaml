# Experiment (docs/RESULTS.md section 10): the first stage of MACT's recipe
# (train_10_tolerance_2e-5.yaml, M = 2e-5) with mixup.max_slot_jump 0.25: a
# pair is mixed only if its neighbour and obstacle slots hold the same objects
# in both steps (as the second stage's finetune_10_stage2_tolerance_3e-6_slot_guard.yaml).
# Experiment (docs/RESULTS.md): train_10.yaml with a tolerance M that binds.
# With M = 0.1 (the reference) the measured energy (1e-5..1e-3) never comes
# near M and beta stays at 1. M = 1e-4 did not bind either (the 128 x 128
# energy model measured 1e-5..1e-4 at beta 1; docs/RESULTS.md); here M = 2e-5
# (0.1 / 5000), below the measured range, and the solver's learning rate
# times 5000 so that the relative step is the reference's (learning_rate * M = 1e-3).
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
output_dir: runs/experiments/train_10_tolerance_2e-5_slot_guard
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
  max_slot_jump: 0.25          # EXPERIMENT: pairs whose slots change occupant are not mixed (absent = all mixed)
energy_model:
  # The discriminator's f(s,a) -> (s', r, d); the library default is the
  # reference's 256 x 256. 128 x 128 makes MACT 1.2x faster per env step and,
  # while beta stays at its bound of 1 (the measured energy is far below
  # beta_solver.tolerance; docs/RESULTS.md), trains bit-identical policies:
  # the learner's random draws do not depend on the energy model's width.
  hidden_sizes: [128, 128]
beta_solver:
  tolerance: 2.0e-5           # EXPERIMENT: M; the reference (default) uses 0.1
  learning_rate: 50.0         # EXPERIMENT: step on log beta per unit of (E - M); default 0.01

# The reference configuration, MACT on the 10-agent scenario, ONE stage: every
# key is optional and the values here are the defaults of learner/local_trainer.h
# (sac.hidden_sizes: the library default is 256 x 256; 128 x 128 is our measured
# choice). This is the paper's setting as the reference code runs it
# (tolerance M = 0.1, which never binds here; no slot guard), not the measured
# recipe: deploy/configs/train_10.yaml is (stages on this file). Experiment
# configs are overlays on this file (`base:`), holding only what they change.
# The service processes (mact_learner, mact_discriminator, mact_actor) read one
# stage; mact_launch and mact_train run a staged file stage by stage.
algorithm: mact               # sac | mact
scenario: deploy/configs/scenario_10.yaml
train_arrival_mode: continue  # training arenas: continue (eq. 5, r_arrival every step inside) | stop
seed: 1
env_steps: 300000             # one env step = one step of one arena (10 agent transitions)
num_arenas: 4
warmup_env_steps: 2000        # uniform random actions first
updates_per_env_step: 1.0     # SAC gradient steps per env step
learning_starts: 5000         # transitions in the buffer before the first update
eval_every: 10000             # env steps
eval_episodes: 20             # fixed evaluation seeds, never used in training
buffer_capacity: 1000000      # transitions
discriminator_every: 4        # SAC updates per energy-model step and beta step
progress_seconds: 10
output_dir: runs/reference_10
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
  # Not in the paper, off when absent (docs/RESULTS.md section 10):
  # max_slot_jump: 0.25        # mix only pairs whose neighbour/obstacle slots hold the same objects (MACT's stage-2 recipe)
  # max_reward_gap: 0.5        # pairs whose rewards differ by more are not mixed (did not help)
energy_model:
  # The discriminator's f(s,a) -> (s', r, d); the library default is the
  # reference's 256 x 256. 128 x 128 makes MACT 1.2x faster per env step and,
  # while beta stays at its bound of 1 (the measured energy is far below
  # beta_solver.tolerance; docs/RESULTS.md), trains bit-identical policies:
  # the learner's random draws do not depend on the energy model's width.
  hidden_sizes: [128, 128]

# Experiment (docs/RESULTS.md section 10): MACT's second stage (section 7d,
# finetune_10_stage2_tolerance_3e-6.yaml) with mixup.max_slot_jump 0.25: a pair
# of consecutive transitions is mixed only if every neighbour and obstacle slot
# of its observations holds the same object in both steps (no presence flag
# changes, no slot position moves more than 0.25 perception ranges = 0.1 m).
# Start from the first stage with M = 2e-5, e.g.
#   --init-checkpoint runs/experiments/train_10_tolerance_2e-5_mact_s1/checkpoint.bin
# Experiment (docs/RESULTS.md section 7): the second training stage. Starts
# from the checkpoint of a 600k-env-step run with the paper's reward and
# trains 300k more env steps with scenario_10_stage2.yaml's reward, in stop
# mode: c_collision -1.0, a proximity cost before contact, and arrival ending
# the agent's episode with r_arrival 5.0 (= 0.05 / (1 - gamma), the value the
# critic learned for staying inside in continue mode). Stop mode is also how
# evaluation and the robots treat an arrived agent. Pick the start with
# --init-checkpoint, e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_10_stage2.yaml \
#     -a mact -s 1 --init-checkpoint runs/long/10_mact_s1/checkpoint.bin -o runs/stage2/10_mact_s1
algorithm: mact
scenario: deploy/configs/experiments/scenario_10_stage2.yaml
train_arrival_mode: stop     # arrival ends the agent's episode (terminal), as in evaluation
init_checkpoint: runs/long/10_mact_s1/checkpoint.bin
seed: 1
env_steps: 300000
num_arenas: 4
warmup_env_steps: 0           # refill the buffer with the loaded policy, not random actions
updates_per_env_step: 1.0
learning_starts: 5000
eval_every: 10000
eval_episodes: 20
buffer_capacity: 1000000
discriminator_every: 4
progress_seconds: 10
output_dir: runs/stage2/10_mact_s1
sac:
  hidden_sizes: [128, 128]
  actor_learning_rate: 3.0e-4
  critic_learning_rate: 3.0e-4
  alpha_learning_rate: 3.0e-4
  gamma: 0.99
  tau: 0.005
  batch_size: 256
  initial_alpha: 1.0            # replaced by the checkpoint's alpha
mixup:
  enabled: true
  initial_beta: 1.0
  adapt_beta: true
  max_slot_jump: 0.25          # EXPERIMENT: pairs whose slots change occupant are not mixed (absent = all mixed)
energy_model:
  hidden_sizes: [128, 128]
beta_solver:
  tolerance: 3.0e-6           # EXPERIMENT: M; the reference (default) uses 0.1
  learning_rate: 300.0        # EXPERIMENT: step on log beta per unit of (E - M); default 0.01

# Experiment (docs/RESULTS.md section 7), 5 agents: the second stage on the
# 5-agent scenario, from the same 10-agent first-stage checkpoints, 150k env steps.
# Otherwise as finetune_10_collision_1.yaml plus a
# proximity cost (scenario_5_collision_1_proximity.yaml: up to -0.2 per
# neighbour or obstacle in a 0.04 m band outside the danger distances), so that
# the policy keeps a margin instead of touching. A second training stage: starts from
# the checkpoint of a 600k-env-step run with the paper's reward (c_collision
# -0.35) and trains 150k more env steps with c_collision = -1.0, so that a
# step in a danger state never pays (progress is at most 0.45 per step).
# From scratch, -1.0 never learns to cross (section 6b); here the policy
# already crosses. Pick the start with --init-checkpoint, e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_10_collision_1_proximity.yaml \
#     -a mact -s 1 --init-checkpoint runs/long/10_mact_s1/checkpoint.bin -o runs/stage2/5_mact_s1
algorithm: mact
scenario: deploy/configs/experiments/scenario_5_collision_1_proximity.yaml
train_arrival_mode: continue
init_checkpoint: runs/long/10_mact_s1/checkpoint.bin
seed: 1
env_steps: 150000
num_arenas: 4
warmup_env_steps: 0           # refill the buffer with the loaded policy, not random actions
updates_per_env_step: 1.0
learning_starts: 5000
eval_every: 10000
eval_episodes: 20
buffer_capacity: 1000000
discriminator_every: 4
progress_seconds: 10
output_dir: runs/stage2/5_mact_s1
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
energy_model:
  hidden_sizes: [128, 128]

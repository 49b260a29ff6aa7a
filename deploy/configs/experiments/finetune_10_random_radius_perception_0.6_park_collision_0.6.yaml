# Experiment (docs/RESULTS.md section 34): a second stage for the parked
# first stage (train_10_random_radius_perception_0.6_park.yaml): the same
# stop-mode training, only the contact made dearer than a step's progress
# (c_collision -0.6), the actor at a sixth of the first stage's learning rate
# (as train_10.yaml's stage 2), 150k env steps:
#   build/learner/mact_train -c deploy/configs/experiments/finetune_10_random_radius_perception_0.6_park_collision_0.6.yaml -s 1 \
#     --init-checkpoint runs/experiments/train_10_random_radius_perception_0.6_park_s1/checkpoint.bin \
#     -o runs/experiments/finetune_10_random_radius_perception_0.6_park_collision_0.6_s1
base: deploy/configs/reference_10.yaml
scenario: deploy/configs/experiments/scenario_10_random_radius_perception_0.6_park_collision_0.6.yaml  # EXPERIMENT
train_arrival_mode: stop      # EXPERIMENT
env_steps: 150000             # EXPERIMENT
warmup_env_steps: 0           # EXPERIMENT: refill the buffer with the loaded policy
output_dir: runs/experiments/finetune_10_random_radius_perception_0.6_park_collision_0.6
select_policy:
  validation_episodes: 50
mixup:
  max_slot_jump: 0.25         # EXPERIMENT
beta_solver:
  tolerance: 2.0e-5           # EXPERIMENT
  learning_rate: 50.0         # EXPERIMENT
sac:
  actor_learning_rate: 5.0e-5 # EXPERIMENT: a sixth of the first stage's 3e-4

# Experiment (docs/RESULTS.md section 16): a curriculum from the fixed layout
# to random arenas. Starts from the default recipe's final checkpoint (the
# paper's layout, both stages of train_10.yaml) and trains 300k env steps on
# random arenas with 8-10 robots, the paper's reward, continue mode, stage 1's
# tolerance and the slot guard, e.g.
#   build/learner/mact_train -c deploy/configs/train_10.yaml -s 3 -o runs/train_10_s3
#   build/learner/mact_train -c deploy/configs/experiments/finetune_10_curriculum_random.yaml -s 3 \
#     --init-checkpoint runs/train_10_s3/checkpoint.bin -o runs/experiments/finetune_10_curriculum_random_s3
base: deploy/configs/reference_10.yaml
scenario: deploy/configs/experiments/scenario_10_random_8_10.yaml  # EXPERIMENT
warmup_env_steps: 0           # EXPERIMENT: refill the buffer with the loaded policy
output_dir: runs/experiments/finetune_10_curriculum_random
mixup:
  max_slot_jump: 0.25         # EXPERIMENT
beta_solver:
  tolerance: 2.0e-5           # EXPERIMENT
  learning_rate: 50.0         # EXPERIMENT

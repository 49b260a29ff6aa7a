# Experiment (docs/RESULTS.md section 14): a second stage for the random-arena
# recipe (recipe_10_random.yaml's stage 1): 150k env steps on random arenas
# with c_collision -0.6, continue mode (the paper's arrival reward), the slot
# guard and stage 2's tolerance. Start from a random-arena first stage, e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_10_random_collision_0.6.yaml -s 1 \
#     --init-checkpoint runs/experiments/recipe_10_random_s1/0_stage1/checkpoint.bin \
#     -o runs/experiments/finetune_10_random_collision_0.6_s1
base: deploy/configs/reference_10.yaml
scenario: deploy/configs/experiments/scenario_10_random_collision_0.6.yaml  # EXPERIMENT
env_steps: 150000             # EXPERIMENT
warmup_env_steps: 0           # EXPERIMENT: refill the buffer with the loaded policy
output_dir: runs/experiments/finetune_10_random_collision_0.6
mixup:
  max_slot_jump: 0.25         # EXPERIMENT
beta_solver:
  tolerance: 3.0e-6           # EXPERIMENT
  learning_rate: 300.0        # EXPERIMENT

# Experiment (docs/RESULTS.md section 16): a second stage for the random-arena
# radius recipe (recipe_10_random_radius.yaml's stage 1) with the proximity
# cost, continue mode, stage 1's tolerance, 300k env steps (the base's budget). Start from that
# recipe's first stage, e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_10_random_radius_proximity.yaml -s 1 \
#     --init-checkpoint runs/experiments/recipe_10_random_radius_s1/0_stage1/checkpoint.bin \
#     -o runs/experiments/finetune_10_random_radius_proximity_s1
base: deploy/configs/reference_10.yaml
scenario: deploy/configs/experiments/scenario_10_random_radius_proximity.yaml  # EXPERIMENT
warmup_env_steps: 0           # EXPERIMENT: refill the buffer with the loaded policy
output_dir: runs/experiments/finetune_10_random_radius_proximity
mixup:
  max_slot_jump: 0.25         # EXPERIMENT
beta_solver:
  tolerance: 2.0e-5           # EXPERIMENT
  learning_rate: 50.0         # EXPERIMENT

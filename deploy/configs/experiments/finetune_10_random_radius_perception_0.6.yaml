# Experiment (docs/RESULTS.md section 17b, probe): a second stage that changes
# nothing but the restart. From recipe_10_random_radius_perception_0.6.yaml's
# first stage (its checkpoint.bin), the first stage's own keys (its scenario,
# reward, tolerance, slot guard) with the loaded policy refilling the buffer:
# does success fall when only the buffer, the energy model and beta start
# afresh, as they do at every stage boundary (learner/local_trainer.h)?
#   build/learner/mact_train -c deploy/configs/experiments/finetune_10_random_radius_perception_0.6.yaml -s 1 -n 60000 \
#     --init-checkpoint runs/experiments/recipe_10_random_radius_perception_0.6_s1/0_stage1/checkpoint.bin \
#     -o runs/ft_p06_restart_s1
base: deploy/configs/reference_10.yaml
scenario: deploy/configs/experiments/scenario_10_random_radius_perception_0.6.yaml  # EXPERIMENT
warmup_env_steps: 0           # EXPERIMENT: refill the buffer with the loaded policy
output_dir: runs/experiments/finetune_10_random_radius_perception_0.6
mixup:
  max_slot_jump: 0.25         # EXPERIMENT
beta_solver:
  tolerance: 2.0e-5           # EXPERIMENT
  learning_rate: 50.0         # EXPERIMENT

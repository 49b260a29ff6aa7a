# Experiment (docs/RESULTS.md section 17b, probe): the second stage of
# recipe_10_random_radius_perception_0.6.yaml (c_collision -0.6, continue mode;
# its success fell from 90% to 25% within 30k env steps) with learning rates
# a third of the first stage's, so the policy drifts slower while the critic
# learns the new cost.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_10_random_radius_perception_0.6_collision_0.6_lr_1e-4.yaml -s 1 \
#     --init-checkpoint runs/experiments/recipe_10_random_radius_perception_0.6_s1/0_stage1/checkpoint.bin \
#     -o runs/ft_p06_collision_0.6_lr_1e-4_s1
base: deploy/configs/experiments/finetune_10_random_radius_perception_0.6.yaml
scenario: deploy/configs/experiments/scenario_10_random_radius_collision_0.6_perception_0.6.yaml  # EXPERIMENT
env_steps: 150000             # EXPERIMENT
output_dir: runs/experiments/finetune_10_random_radius_perception_0.6_collision_0.6_lr_1e-4
sac:
  actor_learning_rate: 1.0e-4   # EXPERIMENT: the first stage's 3e-4
  critic_learning_rate: 1.0e-4  # EXPERIMENT

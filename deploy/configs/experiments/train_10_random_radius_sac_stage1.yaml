# Experiment (docs/RESULTS.md section 15c): SAC trained the same way as
# recipe_10_random_radius.yaml's first stage (600k env steps on random arenas
# with 8-10 robots and the cylinders' radii observed), Table 1's SAC otherwise
# (table1/sac_10.yaml's stage 1: no mixup, no discriminator):
#   build/learner/mact_train -c deploy/configs/experiments/train_10_random_radius_sac_stage1.yaml -s 1 \
#     -o runs/experiments/train_10_random_radius_sac_stage1_s1
base: deploy/configs/reference_10.yaml
algorithm: sac                                                   # EXPERIMENT
scenario: deploy/configs/experiments/scenario_10_random_radius.yaml  # EXPERIMENT
env_steps: 600000                                                # EXPERIMENT
output_dir: runs/experiments/train_10_random_radius_sac_stage1

# Experiment (docs/RESULTS.md section 7): a second training stage. Starts from
# the checkpoint of a 600k-env-step run with the paper's reward (c_collision
# -0.35) and trains 300k more env steps with c_collision = -1.0, so that a
# step in a danger state never pays (progress is at most 0.45 per step).
# From scratch, -1.0 never learns to cross (section 6b); here the policy
# already crosses. Changes the scenario (scenario_10_collision_1.yaml) and
# warmup_env_steps; everything else is deploy/configs/reference_10.yaml.
# The config names no start: give it with --init-checkpoint (without it the
# run starts from fresh networks), e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_10_collision_1.yaml \
#     -a mact -s 1 --init-checkpoint runs/long/10_mact_s1/checkpoint.bin -o runs/finetune/10_mact_s1
base: deploy/configs/reference_10.yaml
scenario: deploy/configs/experiments/scenario_10_collision_1.yaml  # EXPERIMENT: c_collision -1.0
warmup_env_steps: 0           # EXPERIMENT: refill the buffer with the loaded policy, not random actions
output_dir: runs/experiments/finetune_10_collision_1

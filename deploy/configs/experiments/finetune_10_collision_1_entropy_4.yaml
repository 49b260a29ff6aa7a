# Experiment (docs/RESULTS.md section 7): finetune_10_collision_1.yaml with a
# lower entropy target in the second stage (-4 instead of -dim(A) = -2), so
# that the deterministic policy, not the exploration noise, carries an agent
# into the arrival radius. A second training stage: starts from
# the checkpoint of a 600k-env-step run with the paper's reward (c_collision
# -0.35) and trains 300k more env steps with c_collision = -1.0, so that a
# step in a danger state never pays (progress is at most 0.45 per step).
# From scratch, -1.0 never learns to cross (section 6b); here the policy
# already crosses. Changes sac.target_entropy only; everything else is
# finetune_10_collision_1.yaml. The config names no start: give it with
# --init-checkpoint (without it the run starts from fresh networks), e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_10_collision_1_entropy_4.yaml \
#     -a mact -s 1 --init-checkpoint runs/long/10_mact_s1/checkpoint.bin -o runs/finetune_entropy_4/10_mact_s1
base: deploy/configs/experiments/finetune_10_collision_1.yaml
output_dir: runs/experiments/finetune_10_collision_1_entropy_4
sac:
  target_entropy: -4.0          # EXPERIMENT: the default is -dim(A) = -2

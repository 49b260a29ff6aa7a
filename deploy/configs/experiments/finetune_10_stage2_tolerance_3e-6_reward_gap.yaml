# Experiment (docs/RESULTS.md section 10): MACT's second stage (section 7d,
# finetune_10_stage2_tolerance_3e-6.yaml) with mixup.max_reward_gap 0.5: a pair
# of consecutive transitions whose rewards differ by more than 0.5 is not mixed.
# With the stage-2 reward only contact onsets and ends (c_collision -1.0) and
# arrivals (r_arrival 5.0) jump that far; a step's progress is at most
# w_g * v_max * dt = 0.45 and the proximity cost ramps by < 0.05 per step.
# Changes mixup.max_reward_gap only; everything else is finetune_10_stage2_tolerance_3e-6.yaml.
# The config names no start: give it with --init-checkpoint (without it the
# run starts from fresh networks). Start from the first stage with M = 2e-5, e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_10_stage2_tolerance_3e-6_reward_gap.yaml \
#     -a mact -s 1 --init-checkpoint runs/experiments/train_10_tolerance_2e-5_mact_s1/checkpoint.bin
base: deploy/configs/experiments/finetune_10_stage2_tolerance_3e-6.yaml
output_dir: runs/experiments/finetune_10_stage2_tolerance_3e-6_reward_gap
mixup:
  max_reward_gap: 0.5          # EXPERIMENT: pairs across a reward jump are not mixed (absent = all mixed)

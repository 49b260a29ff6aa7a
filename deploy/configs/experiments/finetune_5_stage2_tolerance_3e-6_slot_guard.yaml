# Experiment (docs/RESULTS.md section 10): the 5-agent second stage of MACT's
# recipe (finetune_5_stage2_tolerance_3e-6.yaml) with mixup.max_slot_jump 0.25
# (as finetune_10_stage2_tolerance_3e-6_slot_guard.yaml) and 300k env steps
# (section 9's 5-agent budget; 150k in 7b). Changes mixup.max_slot_jump and
# env_steps; everything else is finetune_5_stage2_tolerance_3e-6.yaml.
# The config names no start: give it with --init-checkpoint (without it the
# run starts from fresh networks). Start from the first stage with M = 2e-5, e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_5_stage2_tolerance_3e-6_slot_guard.yaml \
#     -a mact -s 1 --init-checkpoint runs/experiments/train_10_tolerance_2e-5_mact_s1/checkpoint.bin
base: deploy/configs/experiments/finetune_5_stage2_tolerance_3e-6.yaml
env_steps: 300000             # EXPERIMENT: section 9's 5-agent budget; finetune_5_stage2.yaml 150k
output_dir: runs/experiments/finetune_5_stage2_tolerance_3e-6_slot_guard
mixup:
  max_slot_jump: 0.25          # EXPERIMENT: pairs whose slots change occupant are not mixed (absent = all mixed)

# Experiment (docs/RESULTS.md section 10): MACT's second stage (section 7d,
# finetune_10_stage2_tolerance_3e-6.yaml) with mixup.max_slot_jump 0.25: a pair
# of consecutive transitions is mixed only if every neighbour and obstacle slot
# of its observations holds the same object in both steps (no presence flag
# changes, no slot position moves more than 0.25 perception ranges = 0.1 m).
# Changes mixup.max_slot_jump only; everything else is finetune_10_stage2_tolerance_3e-6.yaml.
# Stage 2 of experiments/recipe_10.yaml (tests/learner/training_stages_test.cpp).
# The config names no start: give it with --init-checkpoint (without it the
# run starts from fresh networks). Start from the first stage with M = 2e-5
# (train_10_tolerance_2e-5_slot_guard.yaml in the recipe), e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_10_stage2_tolerance_3e-6_slot_guard.yaml \
#     -a mact -s 1 --init-checkpoint runs/experiments/train_10_tolerance_2e-5_mact_s1/checkpoint.bin
base: deploy/configs/experiments/finetune_10_stage2_tolerance_3e-6.yaml
output_dir: runs/experiments/finetune_10_stage2_tolerance_3e-6_slot_guard
mixup:
  max_slot_jump: 0.25          # EXPERIMENT: pairs whose slots change occupant are not mixed (absent = all mixed)

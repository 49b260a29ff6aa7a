# Experiment (docs/RESULTS.md section 10): the first stage of MACT's recipe
# (train_10_tolerance_2e-5.yaml, M = 2e-5, 600k env steps) with mixup.max_slot_jump 0.25: a
# pair is mixed only if its neighbour and obstacle slots hold the same objects
# in both steps (as the second stage's finetune_10_stage2_tolerance_3e-6_slot_guard.yaml).
# Changes mixup.max_slot_jump only; everything else is train_10_tolerance_2e-5.yaml.
# Stage 1 of experiments/recipe_10.yaml (tests/learner/training_stages_test.cpp).
base: deploy/configs/experiments/train_10_tolerance_2e-5.yaml
output_dir: runs/experiments/train_10_tolerance_2e-5_slot_guard
mixup:
  max_slot_jump: 0.25          # EXPERIMENT: pairs whose slots change occupant are not mixed (absent = all mixed)

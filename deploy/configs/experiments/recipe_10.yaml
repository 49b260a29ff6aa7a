# MACT's longer recipe on 10 agents (docs/RESULTS.md section 10b: the slot
# guard in both stages, 600k + 300k env steps; 100% / 0.13% on 3 seeds) as ONE
# config: the reference configuration (reference_10.yaml) plus two stages, run
# by one command (the default, deploy/configs/train_10.yaml, is the same
# recipe shortened to 300k + 150k; Table 1's own runs: deploy/configs/table1/):
#   build/learner/mact_train -c deploy/configs/experiments/recipe_10.yaml -s 1 -o runs/recipe_10/10_mact_s1
# Stage 1 = train_10_tolerance_2e-5_slot_guard.yaml, stage 2 =
# finetune_10_stage2_tolerance_3e-6_slot_guard.yaml started from stage 1's
# checkpoint (tests/learner/training_stages_test.cpp checks that each stage's
# effective config equals that file key by key, except output_dir and
# init_checkpoint). Each stage is an overlay on this file without `stages`
# (not on the previous stage): it lists everything it changes from reference_10.
# Each stage writes <output_dir>/<k>_<name>/ (config.yaml = what it ran);
# <output_dir>/curve.csv continues across stages (a trailing `stage` column)
# and gets the last stage's policy.bin and checkpoint.bin. After a Ctrl-C,
# --from-stage NAME reruns the stages from NAME on.
base: deploy/configs/reference_10.yaml
output_dir: runs/experiments/recipe_10
stages:
  - name: stage1                # the paper's reward, continue mode, 600k env steps
    env_steps: 600000
    mixup:
      max_slot_jump: 0.25       # pairs whose slots change occupant are not mixed
    beta_solver:
      tolerance: 2.0e-5         # M that binds (the reference 0.1 never does)
      learning_rate: 50.0       # relative step of the reference: learning_rate * M = 1e-3
  - name: stage2                # stage-2 reward, stop mode, 300k env steps from stage1's checkpoint
    scenario: deploy/configs/experiments/scenario_10_stage2.yaml
    train_arrival_mode: stop    # arrival ends the agent's episode, as in evaluation
    env_steps: 300000
    warmup_env_steps: 0         # refill the buffer with the loaded policy, not random actions
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 3.0e-6
      learning_rate: 300.0

# Table 1, MACT on 10 agents (docs/RESULTS.md section 10a), as ONE config:
#   build/learner/mact_train -c deploy/configs/table1/mact_10.yaml -s SEED -o runs/table1/10_mact_sSEED
# (seeds 1, 2, 3). Stage 1 = experiments/train_10_tolerance_2e-5.yaml (600k env
# steps of the paper's reward, M = 2e-5), stage 2 =
# experiments/finetune_10_stage2_tolerance_3e-6_slot_guard.yaml from stage 1's
# checkpoint (300k env steps, contact cost, stop mode, slot guard, M = 3e-6):
# the two runs behind the table (tests/learner/training_stages_test.cpp checks
# each stage key by key). About 37 minutes per seed in one process here.
base: deploy/configs/reference_10.yaml
output_dir: runs/table1/10_mact
stages:
  - name: stage1
    env_steps: 600000
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0
  - name: stage2
    scenario: deploy/configs/experiments/scenario_10_stage2.yaml
    train_arrival_mode: stop
    env_steps: 300000
    warmup_env_steps: 0
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 3.0e-6
      learning_rate: 300.0

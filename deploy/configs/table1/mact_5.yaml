# Table 1, MACT on 5 agents (docs/RESULTS.md section 10a), as ONE config:
#   build/learner/mact_train -c deploy/configs/table1/mact_5.yaml -s SEED -o runs/table1/5_mact_sSEED
# Stage 1 trains on 10 agents as mact_10.yaml's (experiments/train_10_tolerance_2e-5.yaml),
# stage 2 = experiments/finetune_5_stage2_tolerance_3e-6_slot_guard.yaml on 5 agents
# (300k env steps) from stage 1's checkpoint.
base: deploy/configs/reference_10.yaml
output_dir: runs/table1/5_mact
stages:
  - name: stage1                # on 10 agents
    env_steps: 600000
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0
  - name: stage2                # on 5 agents
    scenario: deploy/configs/experiments/scenario_5_stage2.yaml
    train_arrival_mode: stop
    env_steps: 300000
    warmup_env_steps: 0
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 3.0e-6
      learning_rate: 300.0

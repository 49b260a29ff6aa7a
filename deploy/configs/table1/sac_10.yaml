# Table 1, SAC on 10 agents (docs/RESULTS.md sections 5, 7b and 10a), as ONE config:
#   build/learner/mact_train -c deploy/configs/table1/sac_10.yaml -s SEED -o runs/table1/10_sac_sSEED
# Stage 1 = reference_10.yaml with -a sac and 600k env steps (section 5's
# run_learning.sh line), stage 2 = experiments/finetune_10_stage2.yaml with -a sac
# (300k env steps, contact cost, stop mode) from stage 1's checkpoint.
base: deploy/configs/reference_10.yaml
algorithm: sac
output_dir: runs/table1/10_sac
stages:
  - name: stage1
    env_steps: 600000
  - name: stage2
    scenario: deploy/configs/experiments/scenario_10_stage2.yaml
    train_arrival_mode: stop
    env_steps: 300000
    warmup_env_steps: 0

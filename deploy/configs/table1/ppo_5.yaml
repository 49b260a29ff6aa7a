# Table 1, PPO on 5 agents (docs/RESULTS.md sections 5, 9, 10 and 10a), as ONE config:
#   build/learner/mact_train -c deploy/configs/table1/ppo_5.yaml -s SEED -o runs/table1/5_ppo_sSEED
# (seeds 1, 2, 3). Stage 1 on 10 agents as ppo_10.yaml's (train_ppo_10.yaml,
# 600k env steps), stage 2 = experiments/finetune_ppo_5_stage2_entropy_0.01.yaml
# with -n 300000 (section 9's 5-agent budget) on 5 agents from stage 1's
# checkpoint: the two runs behind the table (section 10's commands; checked key
# by key in tests/learner/training_stages_test.cpp; seed 1's stage 2 from
# ppo_10.yaml's stage 1 rewrote stage2_ppo_entropy/5_ppo_s1's policy.bin byte for
# byte). About 4 minutes per seed in one process here (seed 1: stage 1 178 s,
# stage 2 45 s). mact_train only (the service has no PPO).
base: deploy/configs/train_ppo_10.yaml
output_dir: runs/table1/5_ppo
stages:
  - name: stage1                # on 10 agents
    env_steps: 600000
  - name: stage2                # on 5 agents
    scenario: deploy/configs/experiments/scenario_5_stage2.yaml
    train_arrival_mode: stop
    env_steps: 300000
    ppo:
      entropy_coef: 0.01

# Table 1, PPO on 10 agents (docs/RESULTS.md sections 5, 10 and 10a), as ONE config:
#   build/learner/mact_train -c deploy/configs/table1/ppo_10.yaml -s SEED -o runs/table1/10_ppo_sSEED
# (seeds 1, 2, 3). Stage 1 = train_ppo_10.yaml with 600k env steps (section 5's
# run_learning.sh line), stage 2 = experiments/finetune_ppo_10_stage2_entropy_0.01.yaml
# from stage 1's checkpoint (300k env steps, contact cost, stop mode, entropy
# bonus 0.01; section 10): the two runs behind the table
# (tests/learner/training_stages_test.cpp checks each stage key by key; seed 1
# rewrote both stages' policy.bin byte for byte, docs/results/long/10_ppo_s1 and
# stage2_ppo_entropy/10_ppo_s1). About 4 minutes per seed in one process here
# (seed 1: stage 1 178 s, stage 2 75 s). mact_train only (the service has no PPO).
base: deploy/configs/train_ppo_10.yaml
output_dir: runs/table1/10_ppo
stages:
  - name: stage1
    env_steps: 600000
  - name: stage2
    scenario: deploy/configs/experiments/scenario_10_stage2.yaml
    train_arrival_mode: stop
    env_steps: 300000
    ppo:
      entropy_coef: 0.01

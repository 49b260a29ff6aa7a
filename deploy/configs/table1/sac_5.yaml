# Table 1, SAC on 5 agents (docs/RESULTS.md sections 9 and 10a), as ONE config:
#   build/learner/mact_train -c deploy/configs/table1/sac_5.yaml -s SEED -o runs/table1/5_sac_sSEED
# Stage 1 on 10 agents as sac_10.yaml's, stage 2 = experiments/finetune_5_stage2.yaml
# with -a sac and 300k env steps (section 9's 5-agent budget) on 5 agents.
base: deploy/configs/reference_10.yaml
algorithm: sac
output_dir: runs/table1/5_sac
stages:
  - name: stage1                # on 10 agents
    env_steps: 600000
  - name: stage2                # on 5 agents
    scenario: deploy/configs/experiments/scenario_5_stage2.yaml
    train_arrival_mode: stop
    env_steps: 300000
    warmup_env_steps: 0

# MACT's measured recipe for 5 agents (docs/RESULTS.md, summary and section
# 14): as Table 1's 5-agent MACT, the first stage trains on the 10-agent
# scenario (denser traffic: it transfers to 5 agents, section 9) and the
# second on 5 agents:
#   build/learner/mact_train -c deploy/configs/train_5.yaml -s 1 -o runs/train_5_s1
# 1. 300k env steps of the paper's reward on 10 agents (continue mode), slot guard;
# 2. 150k env steps on 5 agents with a contact cost, stop mode, the actor at
#    a sixth of stage 1's learning rate.
# Both stages tune beta as train_10.yaml's (M = 2e-5, then 3e-6). Stage
# layout, curves and --from-stage as in train_10.yaml.
base: deploy/configs/reference_5.yaml
output_dir: runs/train_5
select_policy:                  # policy.bin: chosen on 50 validation episodes, as train_10.yaml
  validation_episodes: 50
stages:
  - name: stage1                # the paper's reward on 10 agents, continue mode
    scenario: deploy/configs/scenario_10.yaml
    env_steps: 300000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5         # M that binds on this energy scale (the reference 0.1 never does)
      learning_rate: 50.0       # learning_rate * M = 1e-3, the reference's relative step
  - name: stage2                # 5 agents, contact cost, stop mode, from stage1's checkpoint
    scenario: deploy/configs/experiments/scenario_5_stage2.yaml
    train_arrival_mode: stop
    env_steps: 150000
    warmup_env_steps: 0
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 3.0e-6
      learning_rate: 300.0
    sac:
      actor_learning_rate: 5.0e-5  # as train_10.yaml's second stage (docs/RESULTS.md section 21)

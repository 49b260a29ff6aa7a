# Experiment (docs/RESULTS.md section 7b): PPO's second training stage on the
# 5-agent scenario, as finetune_5_stage2.yaml for SAC / MACT: starts from the
# checkpoint of a 600k-env-step PPO first stage on 10 agents and trains 150k
# more env steps with scenario_5_stage2.yaml's reward in stop mode. Changes the
# scenario, train_arrival_mode and env_steps; everything else is
# deploy/configs/train_ppo_5.yaml.
# The config names no start: give it with --init-checkpoint (without it the
# run starts from fresh networks), e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_ppo_5_stage2.yaml -s 1 \
#     --init-checkpoint runs/long/10_ppo_s1/checkpoint.bin -o runs/stage2/5_ppo_s1
base: deploy/configs/train_ppo_5.yaml
scenario: deploy/configs/experiments/scenario_5_stage2.yaml  # EXPERIMENT: the second stage's reward
train_arrival_mode: stop      # EXPERIMENT: arrival ends the agent's episode (terminal), as in evaluation
env_steps: 150000             # EXPERIMENT: one env step = one step of one arena (5 agent transitions); reference 300k
output_dir: runs/experiments/finetune_ppo_5_stage2

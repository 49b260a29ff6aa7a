# Experiment (docs/RESULTS.md section 7): PPO's second training stage, as
# finetune_10_stage2.yaml for SAC / MACT: starts from the checkpoint of a
# 600k-env-step PPO run with the paper's reward and trains 300k more env steps
# with scenario_10_stage2.yaml's reward in stop mode. Changes the scenario and
# train_arrival_mode; everything else is deploy/configs/train_ppo_10.yaml.
# The config names no start: give it with --init-checkpoint (without it the
# run starts from fresh networks), e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_ppo_10_stage2.yaml -s 1 \
#     --init-checkpoint runs/long/10_ppo_s1/checkpoint.bin -o runs/stage2/10_ppo_s1
base: deploy/configs/train_ppo_10.yaml
scenario: deploy/configs/experiments/scenario_10_stage2.yaml  # EXPERIMENT: the second stage's reward
train_arrival_mode: stop      # EXPERIMENT: arrival ends the agent's episode (terminal), as in evaluation
output_dir: runs/experiments/finetune_ppo_10_stage2

# Experiment (docs/RESULTS.md section 7b): the second training stage on the
# 5-agent scenario. Starts from the checkpoint of a 600k-env-step first stage
# on 10 agents (paper reward) and trains 150k more env steps on 5 agents with
# scenario_5_stage2.yaml's reward, in stop mode: c_collision -1.0, a proximity
# cost before contact, and arrival ending the agent's episode with r_arrival
# 5.0 (= 0.05 / (1 - gamma)). Changes the scenario, train_arrival_mode,
# warmup_env_steps and env_steps; everything else is deploy/configs/reference_5.yaml
# (as finetune_10_stage2.yaml is on reference_10.yaml).
# The config names no start: give it with --init-checkpoint (without it the
# run starts from fresh networks), e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_5_stage2.yaml \
#     -a mact -s 1 --init-checkpoint runs/long/10_mact_s1/checkpoint.bin -o runs/stage2/5_mact_s1
base: deploy/configs/reference_5.yaml
scenario: deploy/configs/experiments/scenario_5_stage2.yaml  # EXPERIMENT: the second stage's reward
train_arrival_mode: stop      # EXPERIMENT: arrival ends the agent's episode (terminal), as in evaluation
env_steps: 150000             # EXPERIMENT: one env step = one step of one arena (5 agent transitions); reference 300k
warmup_env_steps: 0           # EXPERIMENT: refill the buffer with the loaded policy, not random actions
output_dir: runs/experiments/finetune_5_stage2

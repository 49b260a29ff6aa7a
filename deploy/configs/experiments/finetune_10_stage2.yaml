# Experiment (docs/RESULTS.md section 7): the second training stage. Starts
# from the checkpoint of a 600k-env-step run with the paper's reward and
# trains 300k more env steps with scenario_10_stage2.yaml's reward, in stop
# mode: c_collision -1.0, a proximity cost before contact, and arrival ending
# the agent's episode with r_arrival 5.0 (= 0.05 / (1 - gamma), the value the
# critic learned for staying inside in continue mode). Stop mode is also how
# evaluation and the robots treat an arrived agent. Changes the scenario,
# train_arrival_mode and warmup_env_steps; everything else (300k env steps,
# the reference's M = 0.1) is deploy/configs/reference_10.yaml.
# The config names no start: give it with --init-checkpoint (without it the
# run starts from fresh networks), e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_10_stage2.yaml \
#     -a mact -s 1 --init-checkpoint runs/long/10_mact_s1/checkpoint.bin -o runs/stage2/10_mact_s1
base: deploy/configs/reference_10.yaml
scenario: deploy/configs/experiments/scenario_10_stage2.yaml  # EXPERIMENT: the second stage's reward
train_arrival_mode: stop      # EXPERIMENT: arrival ends the agent's episode (terminal), as in evaluation
warmup_env_steps: 0           # EXPERIMENT: refill the buffer with the loaded policy, not random actions
output_dir: runs/experiments/finetune_10_stage2

# Probe (docs/RESULTS.md section 7c): finetune_10_stage2.yaml with scenario_10_stage2_proximity_0.1.yaml
# (a proximity cost of up to -0.1 instead of -0.2). The second training stage (section 7):
# starts from the checkpoint of a 600k-env-step run with the paper's reward and
# trains 300k more env steps in stop mode with c_collision -1.0, a proximity cost
# before contact, and arrival ending the agent's episode with r_arrival 5.0.
# Changes the scenario only; everything else is finetune_10_stage2.yaml.
# The config names no start: give it with --init-checkpoint (without it the
# run starts from fresh networks), e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_10_stage2_proximity_0.1.yaml \
#     -a mact -s 1 --init-checkpoint runs/long/10_mact_s1/checkpoint.bin
base: deploy/configs/experiments/finetune_10_stage2.yaml
scenario: deploy/configs/experiments/scenario_10_stage2_proximity_0.1.yaml  # EXPERIMENT: a proximity cost of up to -0.1 instead of -0.2
output_dir: runs/experiments/finetune_10_stage2_proximity_0.1

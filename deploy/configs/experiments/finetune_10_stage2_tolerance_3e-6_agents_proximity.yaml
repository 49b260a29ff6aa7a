# Probe (docs/RESULTS.md section 7d): finetune_10_stage2_tolerance_3e-6.yaml with the
# proximity cost on the other agents only (scenario_10_stage2_agents_proximity.yaml).
# The second training stage (section 7): 300k env steps in stop mode with the
# stage-2 reward (c_collision -1.0, a proximity cost before contact, arrival
# ending the agent's episode with r_arrival 5.0), M = 3e-6. Changes the
# scenario only; everything else is finetune_10_stage2_tolerance_3e-6.yaml.
# The config names no start: give it with --init-checkpoint (without it the
# run starts from fresh networks), e.g. from the first stage with M = 2e-5:
#   build/learner/mact_train -c deploy/configs/experiments/finetune_10_stage2_tolerance_3e-6_agents_proximity.yaml \
#     -a mact -s 1 --init-checkpoint runs/experiments/train_10_tolerance_2e-5_mact_s1/checkpoint.bin
base: deploy/configs/experiments/finetune_10_stage2_tolerance_3e-6.yaml
scenario: deploy/configs/experiments/scenario_10_stage2_agents_proximity.yaml  # EXPERIMENT: proximity cost on agents only
output_dir: runs/experiments/finetune_10_stage2_tolerance_3e-6_agents_proximity

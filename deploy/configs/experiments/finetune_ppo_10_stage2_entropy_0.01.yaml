# Experiment (docs/RESULTS.md section 10): finetune_ppo_10_stage2.yaml with an entropy bonus
# (ppo.entropy_coef 0.01; 0 there, the SB3 default). Without it PPO's second stage
# starts from a policy whose std has collapsed to ~0.09 and its curve stays flat.
# PPO's second training stage (section 7): 300k env steps with
# scenario_10_stage2.yaml's reward in stop mode. Changes ppo.entropy_coef
# only; everything else is finetune_ppo_10_stage2.yaml.
# The config names no start: give it with --init-checkpoint (without it the
# run starts from fresh networks), e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_ppo_10_stage2_entropy_0.01.yaml -s 1 \
#     --init-checkpoint runs/long/10_ppo_s1/checkpoint.bin
base: deploy/configs/experiments/finetune_ppo_10_stage2.yaml
output_dir: runs/experiments/finetune_ppo_10_stage2_entropy_0.01
ppo:
  entropy_coef: 0.01          # EXPERIMENT: entropy bonus weight (SB3 default 0)

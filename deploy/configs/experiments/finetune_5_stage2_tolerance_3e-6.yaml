# Experiment (docs/RESULTS.md section 7d): finetune_5_stage2.yaml with a discriminator
# tolerance that binds in the second stage (M = 3e-6, solver rate 300; the stage-2 energy is 1e-5..5e-5).
# The second training stage on the 5-agent scenario (section 7b): 150k env
# steps in stop mode with scenario_5_stage2.yaml's reward (c_collision -1.0, a
# proximity cost before contact, arrival ending the agent's episode with
# r_arrival 5.0). Changes beta_solver only; everything else is finetune_5_stage2.yaml.
# The config names no start: give it with --init-checkpoint (without it the
# run starts from fresh networks). MACT's recipe (section 7d) starts it from
# the first stage with M = 2e-5, e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_5_stage2_tolerance_3e-6.yaml -a mact -s 1 \
#     --init-checkpoint runs/experiments/train_10_tolerance_2e-5_mact_s1/checkpoint.bin
base: deploy/configs/experiments/finetune_5_stage2.yaml
output_dir: runs/experiments/finetune_5_stage2_tolerance_3e-6
beta_solver:
  tolerance: 3.0e-6           # EXPERIMENT: M; the reference (default) uses 0.1
  learning_rate: 300.0        # EXPERIMENT: step on log beta per unit of (E - M); default 0.01

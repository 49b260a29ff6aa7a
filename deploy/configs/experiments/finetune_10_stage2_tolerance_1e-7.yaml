# Experiment (docs/RESULTS.md section 10): MACT's second stage (section 7d,
# finetune_10_stage2_tolerance_3e-6.yaml) with a
# tolerance far below the stage's energy (M = 1e-7; energy 1e-5..5e-5 at
# beta 1): the discriminator drives beta to its clamp (beta_min 1e-3, eps
# almost always 0 or 1) within ~10k updates, i.e. it switches mixup off for the
# fine-tuning. Changes beta_solver.tolerance only (the solver rate stays 300);
# everything else is finetune_10_stage2_tolerance_3e-6.yaml.
# The config names no start: give it with --init-checkpoint (without it the
# run starts from fresh networks). Start from the first stage with M = 2e-5, e.g.
#   build/learner/mact_train -c deploy/configs/experiments/finetune_10_stage2_tolerance_1e-7.yaml -a mact -s 1 \
#     --init-checkpoint runs/experiments/train_10_tolerance_2e-5_mact_s1/checkpoint.bin
base: deploy/configs/experiments/finetune_10_stage2_tolerance_3e-6.yaml
output_dir: runs/experiments/finetune_10_stage2_tolerance_1e-7
beta_solver:
  tolerance: 1.0e-7           # EXPERIMENT: M; the reference (default) uses 0.1, the 7d stage 3e-6

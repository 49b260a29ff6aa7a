# Experiment (docs/RESULTS.md section 38): train_10.yaml with beta held at 1 in
# the second stage (mixup.adapt_beta off: eps ~ Beta(1, 1), no energy tolerance).
# Where a second stage collapsed, its beta had fallen from 1 to 0.05-0.2 within
# 20-30k env steps; where one held, beta stayed at 0.35-1. Does a beta that
# cannot fall keep the second stage up? From a first stage on disk:
#   build/learner/mact_train -c deploy/configs/experiments/train_10_stage2_beta_fixed.yaml -s SEED -o RUN --from-stage stage2
# The stages are patched by name: only the line marked changes.
base: deploy/configs/train_10.yaml
output_dir: runs/experiments/train_10_stage2_beta_fixed
stages:
  stage2:
    mixup:
      adapt_beta: false         # EXPERIMENT (train_10.yaml: true, tolerance 3e-6)

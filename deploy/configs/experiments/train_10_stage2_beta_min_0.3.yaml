# Experiment (docs/RESULTS.md section 38): train_10.yaml with a floor of 0.3
# under the second stage's beta (beta_solver.beta_min, default 1e-3): the
# tolerance still binds, but beta cannot fall below where the second stages
# that held kept it (0.35-1). From a first stage on disk:
#   build/learner/mact_train -c deploy/configs/experiments/train_10_stage2_beta_min_0.3.yaml -s SEED -o RUN --from-stage stage2
# The stages are patched by name: only the line marked changes.
base: deploy/configs/train_10.yaml
output_dir: runs/experiments/train_10_stage2_beta_min_0.3
stages:
  stage2:
    beta_solver:
      beta_min: 0.3             # EXPERIMENT (default 1e-3)

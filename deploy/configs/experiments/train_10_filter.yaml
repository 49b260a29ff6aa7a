# Experiment (docs/RESULTS.md section 18): the default recipe
# (deploy/configs/train_10.yaml, both stages, the paper's fixed layout) with
# the safety filter on in both stages (the filter is part of the dynamics the
# policy learns; evaluate with it on, experiments/scenario_10_filter.yaml):
#   build/learner/mact_train -c deploy/configs/experiments/train_10_filter.yaml -s 1 \
#     -o runs/experiments/train_10_filter_s1
# Its second stage's actor learns at train_10.yaml's 5e-5 (since RESULTS 21; section 18's
# runs had 3e-4, the default then).
base: deploy/configs/train_10.yaml
output_dir: runs/experiments/train_10_filter
stages:                       # patched by name: their scenarios set
  stage1:
    scenario: deploy/configs/experiments/scenario_10_filter.yaml
  stage2:
    scenario: deploy/configs/experiments/scenario_10_stage2_filter.yaml

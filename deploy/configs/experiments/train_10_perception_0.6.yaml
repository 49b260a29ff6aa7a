# Experiment (docs/RESULTS.md section 17c): the default recipe
# (deploy/configs/train_10.yaml, both stages, the paper's fixed layout) with
# section 17a's wider perception (0.6 m, 5 cylinder slots):
#   build/learner/mact_train -c deploy/configs/experiments/train_10_perception_0.6.yaml -s 1 \
#     -o runs/experiments/train_10_perception_0.6_s1
# Evaluate on experiments/scenario_10_perception_0.6.yaml and experiments/heldout_layouts_perception_0.6.yaml.
# Its second stage's actor learns at train_10.yaml's 5e-5 (since RESULTS 21; section 17c's
# runs had 3e-4, the default then).
base: deploy/configs/train_10.yaml
output_dir: runs/experiments/train_10_perception_0.6
stages:                       # patched by name: their scenarios set
  stage1:
    scenario: deploy/configs/experiments/scenario_10_perception_0.6.yaml
  stage2:
    scenario: deploy/configs/experiments/scenario_10_stage2_perception_0.6.yaml

# Experiment (docs/RESULTS.md section 16): finetune_10_curriculum_random.yaml
# with section 6b's contact cost (c_collision -0.6).
base: deploy/configs/experiments/finetune_10_curriculum_random.yaml
scenario: deploy/configs/experiments/scenario_10_random_8_10_collision_0.6.yaml  # EXPERIMENT
output_dir: runs/experiments/finetune_10_curriculum_random_collision_0.6

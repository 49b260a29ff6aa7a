# Probe: the first stage of deploy/configs/train_10.yaml alone (as a run without stages).
base: deploy/configs/reference_10.yaml
output_dir: runs/probes/stage1_only
env_steps: 300000
mixup:
  max_slot_jump: 0.25
beta_solver:
  tolerance: 2.0e-5
  learning_rate: 50.0

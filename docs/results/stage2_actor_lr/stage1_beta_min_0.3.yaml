# Probe (docs/RESULTS.md section 21): the first stage of deploy/configs/train_10.yaml
# alone (as docs/results/stage2_collapse/stage1_only.yaml), with beta held at 0.3
# or above: does the cluster's first stage keep its contact because its beta falls
# to 0.05 or below?
base: deploy/configs/reference_10.yaml
output_dir: runs/probes/stage1_beta_min_0.3
env_steps: 300000
mixup:
  max_slot_jump: 0.25
beta_solver:
  tolerance: 2.0e-5
  learning_rate: 50.0
  beta_min: 0.3                 # PROBE (default 1e-3)

# Probe (issue 11, session 18): one process, the recipe's first stage only,
# with the cluster's 4,000 random warm-up env steps (two actors x 2,000)
# instead of one process's 2,000.
base: deploy/configs/train_10.yaml
output_dir: runs/w4000
warmup_env_steps: 4000
stages:
  - name: stage1
    env_steps: 300000
    mixup:
      max_slot_jump: 0.25
    beta_solver:
      tolerance: 2.0e-5
      learning_rate: 50.0

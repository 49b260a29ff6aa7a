# Probe (docs/RESULTS.md section 22): the first stage of deploy/configs/train_10.yaml
# alone (as docs/results/stage2_collapse/stage1_only.yaml), the actor at a third of
# its learning rate: is the cluster's first stage a delayed feedback loop that the
# actor's step size makes oscillate?
base: deploy/configs/reference_10.yaml
output_dir: runs/probes/stage1_alr1e-4
env_steps: 300000
mixup:
  max_slot_jump: 0.25
beta_solver:
  tolerance: 2.0e-5
  learning_rate: 50.0
sac:
  actor_learning_rate: 1.0e-4   # PROBE (default 3e-4)

# Probe (docs/RESULTS.md section 20): deploy/configs/train_10.yaml with the
# critics alone for the second stage's first 20,000 updates.
# A `stages` list replaces the base's whole list, so both stages are written
# out; only the line marked PROBE differs from train_10.yaml.
# Needs a build with critic_warmup.patch (the key critic_warmup_updates).
base: deploy/configs/train_10.yaml
output_dir: runs/probes/train_10_cw20k
stages:
  - name: stage1
    env_steps: 300000
    mixup: {max_slot_jump: 0.25}
    beta_solver: {tolerance: 2.0e-5, learning_rate: 50.0}
  - name: stage2
    scenario: deploy/configs/experiments/scenario_10_stage2.yaml
    train_arrival_mode: stop
    env_steps: 150000
    warmup_env_steps: 0
    critic_warmup_updates: 20000   # PROBE (critic_warmup.patch)
    mixup: {max_slot_jump: 0.25}
    beta_solver: {tolerance: 3.0e-6, learning_rate: 300.0}

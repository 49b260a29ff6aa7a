# Probe (session 20): the README's cluster (deploy/configs/cluster_10.yaml) with every process
# reading train_10_lockstep.yaml (this folder). Run from the repository root.
bin_dir: build
output_dir: runs/cluster_10_lockstep
domain: 0
learner: {config: docs/results/lockstep/train_10_lockstep.yaml}
discriminator: {config: docs/results/lockstep/train_10_lockstep.yaml, enabled: true, idle_priority: false}
actors: {count: 2, config: docs/results/lockstep/train_10_lockstep.yaml, extra_args: [--arenas, '2']}
restart: {policy: on_failure, max_restarts: 3}
pin_learner: true
# The discriminator at normal priority: under SCHED_IDLE (the README's cluster) it fell ~2,000
# steps (~8,000 updates) behind the learner by 180k env steps of the first stage with this
# clocking (0-15 behind as shipped), so its beta came ~10 s late.

# section 32's clocked cluster (docs/results/lockstep/cluster_10_lockstep.yaml) for ed69704's binaries
# (/work/bin21), its configs as that commit had them (scenario files from git show ed69704:...)
bin_dir: /work/bin21/bin
output_dir: /work/runs/s24/ed/cl
domain: 0
learner: {config: /work/runs/s24/ed/train_ed.yaml}
discriminator: {config: /work/runs/s24/ed/train_ed.yaml, enabled: true, idle_priority: false}
actors: {count: 2, config: /work/runs/s24/ed/train_ed.yaml, extra_args: [--arenas, '2']}
restart: {policy: on_failure, max_restarts: 3}
pin_learner: true

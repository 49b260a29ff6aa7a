# A local cluster for 10 agents: one learner, one discriminator, two actors
# over DDS on this machine. Run from the repository root:
#   build/deploy/tools/mact_launch -c deploy/configs/cluster_10.yaml
# Keys and behaviour: docs/CLUSTER.md, "Launcher". Paths are relative to the
# folder mact_launch runs in. The processes read the training YAML (their own
# default); point a role at its own file when it has one. They read the
# cluster's recipe, train_10_cluster.yaml: mact_train's recipe (train_10.yaml)
# unchanged, plus the service's hand-over, free-running actors behind a
# staging mark (its header says how; docs/RESULTS.md sections 27, 37, 38).
bin_dir: build          # where learner/mact_learner, discriminator/mact_discriminator, actor/mact_actor live
output_dir: runs/cluster_10
domain: 0
# The learner's update on two threads (service.update_threads 0 = auto: 2
# where the learner may use more than one CPU; with pin_learner the helper
# runs on the CPUs beside the learner's), the discriminator under SCHED_IDLE
# (idle_priority), so that it does not delay the helper: it takes the CPU
# time the others leave, 25-39% of its budgeted steps on 2 cores (one per 4
# learner updates; one process takes all of them), and beta follows the
# energy more slowly. 506-555 s a run, 1.55x one process's wall-clock on the
# mean, five of five inside in RESULTS 38, seven of eleven on seeds 41-51 where
# one process was inside on nine (RESULTS 39; docs/BENCHMARKS.md, "Learner
# updates/s"). At normal priority it takes all of its steps, in 569-592 s,
# and the two runs of that missed (experiments/cluster_10_discriminator_normal.yaml,
# RESULTS 38). Clocked as one process steps, with the discriminator at
# normal priority, 1.29x: experiments/cluster_10_clocked.yaml. The one-thread timing:
# experiments/cluster_10_one_update_thread.yaml.
learner: {config: deploy/configs/train_10_cluster.yaml}
discriminator: {config: deploy/configs/train_10_cluster.yaml, enabled: true, idle_priority: true}
# Two actors of 2 arenas each: the 4 arenas of the recipe's num_arenas, as the
# in-process trainer steps them (so the two train on the same data shape).
actors: {count: 2, config: deploy/configs/train_10_cluster.yaml, extra_args: [--arenas, '2']}
restart: {policy: on_failure, max_restarts: 3}
# The learner alone on one CPU, the discriminator and actors on the others:
# on 2 cores the hot swap's p99 is 1.6-3.1 ms instead of ~5 ms, the training
# as fast (docs/BENCHMARKS.md, "Hot swap"). No effect on a one-CPU machine.
pin_learner: true

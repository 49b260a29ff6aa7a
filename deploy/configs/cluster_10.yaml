# A local cluster for 10 agents: one learner, one discriminator, two actors
# over DDS on this machine. Run from the repository root:
#   build/deploy/tools/mact_launch -c deploy/configs/cluster_10.yaml
# Keys and behaviour: docs/CLUSTER.md, "Launcher". Paths are relative to the
# folder mact_launch runs in. The processes read the training YAML (their own
# default); point a role at its own file when it has one. They read the
# cluster's recipe, train_10_cluster.yaml (its header says how and why it
# differs from train_10.yaml).
bin_dir: build          # where learner/mact_learner, discriminator/mact_discriminator, actor/mact_actor live
output_dir: runs/cluster_10
domain: 0
# The learner's update on ONE thread, the discriminator at normal priority:
# with two update threads (and the discriminator under SCHED_IDLE) the cluster
# trains 1.42x as fast as one process, but none of three runs ended inside
# the target, and on the paired seed (23) this timing did (100% / 0.44%
# against 62% / 1.11%; docs/RESULTS.md section 25). The fast timing:
# experiments/cluster_10_two_update_threads.yaml.
learner: {config: deploy/configs/train_10_cluster.yaml, extra_args: [--update-threads, "1"]}
discriminator: {config: deploy/configs/train_10_cluster.yaml, enabled: true}
# Two actors of 2 arenas each: the 4 arenas of the recipe's num_arenas, as the
# in-process trainer steps them (so the two train on the same data shape).
actors: {count: 2, config: deploy/configs/train_10_cluster.yaml, extra_args: [--arenas, '2']}
restart: {policy: on_failure, max_restarts: 3}
# The learner alone on one CPU, the discriminator and actors on the others:
# on 2 cores the hot swap's p99 is 1.6-3.1 ms instead of ~5 ms, the training
# as fast (docs/BENCHMARKS.md, "Hot swap"). No effect on a one-CPU machine.
pin_learner: true

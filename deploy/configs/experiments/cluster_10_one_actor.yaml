# Experiment (docs/RESULTS.md sections 35, 36): the README's local cluster with
# one actor of 4 arenas instead of two of 2 (the same 4 arenas, as
# mact_train steps them), clocked as one process as in cluster_10_clocked.yaml
# (the default of sections 32-37, on which it is based):
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c deploy/configs/experiments/cluster_10_one_actor.yaml -s 39 -o runs/cluster_one_actor_s39'
# On 2 cores both actors shared the CPU beside the learner's with the
# update's helper and the discriminator; one actor is one process less to
# wake at every policy. Measured (RESULTS 36): 568-639 s (1.37x one process
# on the mean) but inside issue 12's target on three of seven seeds, where
# the clocked two-actor cluster is on fifteen of twenty-two runs: not kept.
base: deploy/configs/experiments/cluster_10_clocked.yaml
output_dir: runs/experiments/cluster_10_one_actor
learner: {config: deploy/configs/experiments/train_10_cluster_one_actor.yaml}
discriminator: {config: deploy/configs/experiments/train_10_cluster_one_actor.yaml}
actors: {count: 1, config: deploy/configs/experiments/train_10_cluster_one_actor.yaml, extra_args: [--arenas, '4']}

# Experiment (docs/RESULTS.md sections 25, 26): the README's local cluster
# with the learner's update on one thread (the rest as cluster_10.yaml
# ships it: the discriminator under SCHED_IDLE, as in sections 25-26), the
# timing before two update threads became the default:
# 742-758 s for the recipe of sections 22-26 against 853 s in one process
# (1.13x).
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c deploy/configs/experiments/cluster_10_one_update_thread.yaml -s 22 -o runs/cluster_one_thread_s22'
base: deploy/configs/cluster_10.yaml
output_dir: runs/experiments/cluster_10_one_update_thread
learner: {extra_args: [--update-threads, "1"]}

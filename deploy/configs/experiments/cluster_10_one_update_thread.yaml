# Experiment (docs/RESULTS.md section 25): the README's local cluster with the
# learner's update on one thread and the discriminator at normal priority, as
# before commit 91b33b8 (the same arithmetic, 1.4x slower), to tell whether
# the faster learner changes what the cluster learns.
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c deploy/configs/experiments/cluster_10_one_update_thread.yaml -s 23 -o runs/cluster_one_thread_s23'
base: deploy/configs/cluster_10.yaml
output_dir: runs/experiments/cluster_10_one_update_thread
learner: {extra_args: [--update-threads, "1"]}
discriminator: {idle_priority: false}

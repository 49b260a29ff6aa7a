# Experiment (docs/RESULTS.md section 25): the README's local cluster with the
# learner's update on two threads and the discriminator on idle CPU time
# (SCHED_IDLE, so that it does not delay the update's helper): 595-599 s
# against 853 s in one process (1.42x), but none of three runs (seeds 22-24)
# ended inside issue 12's target; on seed 23 the shipped timing did.
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c deploy/configs/experiments/cluster_10_two_update_threads.yaml -s 23 -o runs/cluster_two_threads_s23'
base: deploy/configs/cluster_10.yaml
output_dir: runs/experiments/cluster_10_two_update_threads
learner: {extra_args: [--update-threads, "2"]}
discriminator: {idle_priority: true}

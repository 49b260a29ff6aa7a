# Experiment (docs/RESULTS.md section 38): the README's local cluster with the
# discriminator at normal priority instead of SCHED_IDLE. Free-running, with
# evaluations beside the updates (section 33) and the update's helper taking
# more of CPU 0 (section 35), SCHED_IDLE left the discriminator 25-39% of its
# budgeted steps (one per discriminator_every = 4 learner updates; one process
# takes all of them); in sections 27-31 it took all of them. Measured
# (RESULTS 38, seeds 41 and 42): all its steps, 569 s and 592 s (1.45x and
# 1.39x one process; 555 s and 532 s as shipped), and both runs missed issue
# 12's target (82% / 0.32%, 84% / 0.89%; as shipped 100% / 0.08%, 100% / 0.27%).
#   unshare -n sh -c 'ip link set lo up && exec build/deploy/tools/mact_launch \
#     -c deploy/configs/experiments/cluster_10_discriminator_normal.yaml -s 41 -o runs/cluster_discriminator_normal_s41'
base: deploy/configs/cluster_10.yaml
output_dir: runs/experiments/cluster_10_discriminator_normal
discriminator: {idle_priority: false}   # EXPERIMENT (cluster_10.yaml: true)

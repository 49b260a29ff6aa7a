# Probe (docs/RESULTS.md section 20): the README's cluster without the
# discriminator process; with MACT_PROBE_INLINE_DISC=1 in the environment a
# learner built with probe_inline_discriminator.patch steps the discriminator
# on its own buffer once per discriminator_every updates, as in one process.
base: deploy/configs/cluster_10.yaml
output_dir: runs/probes/cluster_10_inline_discriminator
discriminator: {enabled: false}

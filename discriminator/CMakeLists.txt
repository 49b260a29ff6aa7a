# discriminator: filled in by its issue

# learner: filled in by its issue

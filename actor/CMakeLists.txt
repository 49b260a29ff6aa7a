# actor: filled in by its issue

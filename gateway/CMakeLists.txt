# gateway: filled in by its issue

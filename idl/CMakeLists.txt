# idl: filled in by its issue

#!/bin/sh
# Runs "$@" in a private network namespace that has only a loopback interface,
# so DDS traffic cannot leave the machine even if a profile were wrong. Where
# namespaces are not permitted (not root, containers without CAP_SYS_ADMIN) it
# runs the command as it is; the default profile alone keeps traffic on shared
# memory and 127.0.0.1.
if command -v unshare >/dev/null 2>&1 && command -v ip >/dev/null 2>&1 \
    && unshare -n sh -c 'ip link set lo up' 2>/dev/null; then
  exec unshare -n sh -c 'ip link set lo up && exec "$@"' sh "$@"
fi
echo "run_isolated.sh: no private network namespace here; running in the host's" >&2
exec "$@"

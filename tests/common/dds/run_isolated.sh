#!/bin/sh
# Runs "$@" in a private network namespace that has only a loopback interface,
# so DDS traffic cannot leave the machine even if a profile were wrong: as
# root `unshare -n`, else as a user `unshare -rn` (a user namespace). Where
# neither is permitted the test is SKIPPED (exit 77, ctest's SKIP_RETURN_CODE),
# never run on the host's network.
if command -v unshare >/dev/null 2>&1 && command -v ip >/dev/null 2>&1; then
  for flags in -n -rn; do
    if unshare $flags sh -c 'ip link set lo up' 2>/dev/null; then
      # Also a private /dev/shm where a mount namespace is allowed: no
      # shared-memory segment left by a killed process of another run (or a
      # mutex its owner died holding) reaches this test.
      if unshare $flags -m sh -c 'mount -t tmpfs tmpfs /dev/shm' 2>/dev/null; then
        exec unshare $flags -m sh -c 'mount -t tmpfs tmpfs /dev/shm && ip link set lo up && exec "$@"' sh "$@"
      fi
      exec unshare $flags sh -c 'ip link set lo up && exec "$@"' sh "$@"
    fi
  done
fi
echo "run_isolated.sh: SKIPPED: no private network namespace can be made here (unshare -n and -rn refused)" >&2
exit 77

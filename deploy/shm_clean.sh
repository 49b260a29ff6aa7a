#!/usr/bin/env bash
# Removes the shared-memory files that killed Fast DDS processes left in
# /dev/shm: `fastdds shm clean` (ports and segments, /dev/shm/fastrtps_*),
# then the data-sharing segments (/dev/shm/fast_datasharing_*) that no
# running process has mapped, which `fastdds shm clean` leaves.
#
#   deploy/shm_clean.sh [--dry-run]     (--dry-run: list what would go)
#
# A segment a live process maps is never touched; a user can only remove
# its own files (/dev/shm is sticky), and those are the ones whose mappings
# it can read in /proc/<pid>/maps. MACT_SHM_DIR: another folder to check
# instead of /dev/shm (then `fastdds shm clean`, which knows only /dev/shm,
# is not run; the tests use it).
dry_run=0
case "${1:-}" in
  -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  --dry-run) dry_run=1 ;;
  "") ;;
  *) echo "shm_clean: unknown option '$1' (see --help)" >&2; exit 2 ;;
esac
set -uo pipefail
shm=${MACT_SHM_DIR:-/dev/shm}

if [ "$dry_run" -eq 0 ] && [ "$shm" = /dev/shm ]; then
  if command -v fastdds > /dev/null 2>&1; then
    fastdds shm clean > /dev/null 2>&1 || echo "shm_clean: 'fastdds shm clean' failed; going on" >&2
  else
    echo "shm_clean: no 'fastdds' (package fastdds-tools); only data-sharing segments are checked" >&2
  fi
fi

shopt -s nullglob
segments=("$shm"/fast_datasharing_*)
if [ "${#segments[@]}" -eq 0 ]; then
  echo "shm_clean: no data-sharing segments in $shm"
  exit 0
fi
# Every file some process maps, once (a process whose maps we cannot read
# maps nothing of ours).
mapped=$(cat /proc/[0-9]*/maps 2>/dev/null | awk '$6 != "" {print $6}' | sort -u)
removed=0; kept=0; failed=0
for f in "${segments[@]}"; do
  if grep -qxF "$f" <<< "$mapped"; then
    kept=$((kept + 1))
  elif [ "$dry_run" -eq 1 ]; then
    echo "would remove $f"; removed=$((removed + 1))
  elif rm -f -- "$f" 2>/dev/null && [ ! -e "$f" ]; then
    removed=$((removed + 1))
  else
    failed=$((failed + 1))
  fi
done
verb=removed; [ "$dry_run" -eq 1 ] && verb="would remove"
echo "shm_clean: $verb $removed unused data-sharing segment(s), kept $kept in use"
if [ "$failed" -gt 0 ]; then
  echo "shm_clean: $failed unused segment(s) could not be removed (another user's?)" >&2
  exit 1
fi

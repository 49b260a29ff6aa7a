#!/bin/sh
# deploy/shm_clean.sh removes a data-sharing segment no process maps and
# keeps one a live process maps (here: a copy of `sleep`, running, named as a
# segment: its executable is in its /proc/<pid>/maps). In a temp folder of
# its own (MACT_SHM_DIR), never /dev/shm. Usage: shm_clean_test.sh SOURCE_DIR
set -u
src=$1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/mact_shm_clean_test.XXXXXX") || exit 1
pid=""
cleanup() { [ -n "$pid" ] && kill "$pid" 2>/dev/null; wait 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

dead="$tmp/fast_datasharing_01.0f.dead_0.0.1.4"
live="$tmp/fast_datasharing_01.0f.live_0.0.2.4"
other="$tmp/fastrtps_port7411"
head -c 4096 /dev/zero > "$dead"
head -c 4096 /dev/zero > "$other"
cp "$(command -v sleep)" "$live"
"$live" 60 &
pid=$!
# the process maps its executable once exec'd
i=0
while ! grep -qF "$live" /proc/$pid/maps 2>/dev/null; do
  i=$((i + 1)); [ "$i" -gt 100 ] && fail "the stand-in process never mapped $live"
  sleep 0.05
done

out=$(MACT_SHM_DIR="$tmp" bash "$src/deploy/shm_clean.sh" --dry-run) || fail "--dry-run exited non-zero: $out"
echo "$out"
[ -e "$dead" ] || fail "--dry-run removed $dead"
echo "$out" | grep -qF "would remove $dead" || fail "--dry-run did not list $dead"
echo "$out" | grep -qF "$live" && fail "--dry-run listed the mapped $live"

out=$(MACT_SHM_DIR="$tmp" bash "$src/deploy/shm_clean.sh") || fail "exited non-zero: $out"
echo "$out"
[ -e "$dead" ] && fail "the unmapped segment $dead is still there"
[ -e "$live" ] || fail "the mapped segment $live was removed"
[ -e "$other" ] || fail "a file that is not a data-sharing segment was removed"
echo "$out" | grep -qF "removed 1 unused data-sharing segment(s), kept 1 in use" || fail "unexpected summary: $out"

MACT_SHM_DIR="$tmp" bash "$src/deploy/shm_clean.sh" --bogus > /dev/null 2>&1 && fail "an unknown option was accepted"
echo "PASS"

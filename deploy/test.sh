#!/usr/bin/env bash
# The test command: installs dependencies, builds with warnings as errors and
# runs the default test set (unit, integration, short learning tests).
# Long learning runs and benchmarks are not part of it (see docs/).
case "${1:-}" in -h|--help) sed -n '2,4p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/setup.sh
bash deploy/build.sh -DMACT_WERROR=ON
# Stale shared-memory segments from killed runs would confuse DDS tests.
bash deploy/shm_clean.sh > /dev/null || true
cd "${MACT_BUILD_DIR:-build}"
ctest --output-on-failure -L 'unit|integration|learning' -j 2

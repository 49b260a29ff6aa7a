#!/usr/bin/env bash
# Installs every build and run dependency of MACT from Debian 12's packages.
# Idempotent; works as root or as a user with sudo. Nothing is downloaded from
# anywhere but the Debian package registry.
case "${1:-}" in -h|--help) sed -n '2,4p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
set -euo pipefail

PACKAGES=(
  build-essential cmake git pkg-config
  libeigen3-dev libbox2d-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  cyclonedds-dev cyclonedds-tools libddsc0debian libcycloneddsidl0
  libyaml-cpp-dev libcli11-dev libspdlog-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox iproute2 util-linux
)

if [ "$(id -u)" -eq 0 ]; then
  SUDO=()
elif command -v sudo > /dev/null 2>&1; then
  SUDO=(sudo)
else
  echo "setup: run as root (or install sudo): missing packages must be installed with apt-get" >&2
  SUDO=(false)
fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update -qq
"${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"

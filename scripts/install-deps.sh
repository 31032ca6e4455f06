#!/usr/bin/env bash
# Installs the Debian packages Seiche needs to build, test and plot, if any are missing.
# Used by ./run.sh and ./test.sh; safe to run again (does nothing when all are present).
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libmuparser-dev libtinyxml2-dev libvtk9-dev libgdal-dev
  libgtest-dev libgmock-dev libbenchmark-dev libomp-dev
  python3 python3-matplotlib python3-numpy python3-vtk9
)
if [ "${SEICHE_EXTRA_PACKAGES:-}" != "" ]; then
  # shellcheck disable=SC2206
  packages+=(${SEICHE_EXTRA_PACKAGES})
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "seiche: installing Debian packages: ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2

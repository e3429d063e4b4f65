#!/usr/bin/env bash
# Installs every Debian 12 package VST needs to build, test and run.
# Idempotent and non-interactive: packages already present are left alone.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libopenmesh-dev libcgal-dev libgmp-dev libmpfr-dev libtet1.5-dev
  libglm-dev libopenimageio-dev openimageio-tools libtomlplusplus-dev
  libcli11-dev libspdlog-dev libfmt-dev libeigen3-dev libhdf5-dev
  libgtest-dev libgmock-dev libbenchmark-dev libomp-dev
  clang-14 libclang-rt-14-dev
  file dpkg-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"

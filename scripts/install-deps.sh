#!/usr/bin/env bash
# Installs the Debian 12 packages Lintel builds and tests with; skips what is already there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libopencv-dev nlohmann-json3-dev libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  qt6-base-dev qt6-charts-dev qt6-serialport-dev qt6-qpa-plugins libgl1-mesa-dev fonts-dejavu-core
  libqt6opengl6-dev  # Qt6Charts needs it; only a Recommends of qt6-base-dev
  libceres-dev clang libclang-rt-14-dev
  xvfb xauth
  qemu-system-x86 busybox-static binutils  # the V4L2 test boots vivid in a VM
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
echo "lintel: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"

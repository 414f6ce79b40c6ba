#!/usr/bin/env bash
# Installs the Debian 12 packages Lintel builds and tests with; skips what is already there.
#   scripts/install-deps.sh             everything: the bench (Qt 6), the tests, fuzzers, VM test
#   scripts/install-deps.sh --headless  the chair's build (-DLINTEL_BUILD_GUI=OFF): no Qt at all
set -euo pipefail

# Only the OpenCV modules Lintel uses: libopencv-dev would bring highgui and with it Qt 5.
headless=(
  build-essential cmake ninja-build pkg-config git
  python3  # the include-versus-link check (scripts/check-links.py), a test of the suite
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev
  libopencv-video-dev libopencv-ml-dev nlohmann-json3-dev libeigen3-dev libceres-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libespeak-ng-dev libasound2-dev  # speech: espeak-ng's voice, the ALSA sound output
)
packages=("${headless[@]}")
if [ "${1:-}" != "--headless" ]; then
  packages+=(
    libopencv-dev
    qt6-base-dev qt6-charts-dev qt6-serialport-dev qt6-qpa-plugins libgl1-mesa-dev fonts-dejavu-core
    libqt6opengl6-dev  # Qt6Charts needs it; only a Recommends of qt6-base-dev
    libqt6svg6  # draws the SVG icons (resources/icons)
    clang libclang-rt-14-dev  # the fuzzers
    clang-format clang-tidy  # make lint
    xvfb xauth  # screenshots
    qemu-system-x86 busybox-static binutils  # the V4L2 test boots vivid in a VM
  )
fi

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

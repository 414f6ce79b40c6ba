#!/usr/bin/env bash
# The README on a machine with nothing installed: a Debian 12 root made with debootstrap from
# the package archive this machine reaches, a clean clone of HEAD copied in, then
#   1. the chair's build: scripts/install-deps.sh --headless, -DLINTEL_BUILD_GUI=OFF, its
#      tests, and a check that no Qt package is installed and `lintel` links no Qt;
#   2. the README's two commands, `make run` and `make test`, with everything installed.
# Each step's time and result go to build/fresh/report.txt. Needs root (debootstrap, chroot).
#   scripts/fresh-check.sh [WORK_DIR]      (default build/fresh; DEBIAN_MIRROR to override)
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
work="$(realpath -m "${1:-$repo/build/fresh}")"
mirror="${DEBIAN_MIRROR:-http://deb.debian.org/debian}"
root="$work/root"
report="$work/report.txt"

if [ "$(id -u)" -ne 0 ]; then
  echo "fresh-check: needs root (debootstrap and chroot); try sudo $0" >&2
  exit 2
fi
command -v debootstrap >/dev/null || {
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap
}
mkdir -p "$work"

unmount() {
  for m in dev/pts dev proc sys; do
    mountpoint -q "$root/$m" && umount -l "$root/$m" || true
  done
}
trap unmount EXIT

step() {  # step NAME COMMAND...: runs it, records its time and result
  local name="$1" start end rc=0
  shift
  start=$(date +%s)
  echo "fresh-check: $name" >&2
  "$@" || rc=$?
  end=$(date +%s)
  printf '%-44s %5d s  %s\n' "$name" $((end - start)) "$([ $rc -eq 0 ] && echo ok || echo "FAILED ($rc)")" |
    tee -a "$report"
  return $rc
}

# A fresh root every time, from a minimal base kept as a tarball (debootstrap is the slow part).
base="$work/bookworm-minbase.tar"
unmount
rm -rf "$root"
: >"$report"
echo "fresh-check of $(git -C "$repo" rev-parse --short HEAD) on $(date -u +%F)" | tee -a "$report"
if [ ! -f "$base" ]; then
  step "debootstrap bookworm (minbase)" debootstrap --variant=minbase bookworm "$root.new" "$mirror"
  tar -C "$root.new" -cf "$base" .
  rm -rf "$root.new"
fi
mkdir -p "$root"
tar -C "$root" -xf "$base"
cat >"$root/etc/apt/sources.list" <<SOURCES
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb ${mirror%/debian}/debian-security bookworm-security main
SOURCES
cp /etc/resolv.conf "$root/etc/resolv.conf"
mount -t proc proc "$root/proc"
mount -t sysfs sys "$root/sys"
mount --bind /dev "$root/dev"
mount --bind /dev/pts "$root/dev/pts"

# What a user clones: the committed HEAD, nothing of this checkout's build or ../shared.
git clone -q --no-hardlinks "$repo" "$root/home/user/lintel"
in_root() { chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin \
  LANG=C.UTF-8 /bin/bash -o pipefail -c "cd /home/user/lintel && $1"; }

step "headless: install-deps.sh --headless" in_root "./scripts/install-deps.sh --headless"
step "headless: no Qt package installed" in_root "! dpkg -l | grep -E '^ii +(libqt|qt)[0-9]'"
step "headless: configure, build (GUI OFF)" in_root \
  "cmake -S . -B build-headless -G Ninja -DCMAKE_BUILD_TYPE=Release -DLINTEL_BUILD_GUI=OFF \
   -DLINTEL_BUILD_BENCHMARKS=OFF >/dev/null && cmake --build build-headless -j \$(nproc)"
step "headless: ctest" in_root "ctest --test-dir build-headless -j \$(nproc) --output-on-failure \
   | grep -E 'tests passed|tests failed|Failed|Skipped'"
step "headless: lintel links no Qt" in_root "! ldd build-headless/app/lintel | grep -i qt"
step "headless: make-run equivalent (loop on sim:corridor)" in_root \
  "build-headless/app/lintel --no-gui loop --summary /tmp/summary.json | tail -n 3"
step "README: make run" in_root "make run 2>&1 | tail -n 5"
step "README: make test" in_root "make test 2>&1 | grep -E 'tests passed|tests failed|Failed|Skipped'"
echo "fresh-check: all steps passed; $report" >&2

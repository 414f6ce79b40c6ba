#!/usr/bin/env bash
# Boots a QEMU virtual machine with Debian's kernel and its vivid module (the kernel's
# virtual video test driver) and runs lintel_vivid_vm_test inside it as root. The host needs
# qemu-system-x86, busybox-static and network access to Debian's archive once (the kernel
# package is cached in build/vm). Exit status: the test's.
#   scripts/vivid-vm.sh [build-dir]   (VM_TIMEOUT seconds, default 600, bounds the whole run)
set -euo pipefail
BUILD=${1:-build}
VM=$BUILD/vm
TEST=$BUILD/tests/camera/lintel_vivid_vm_test
TIMEOUT=${VM_TIMEOUT:-600}
[ -x "$TEST" ] || { echo "vivid-vm: $TEST is not built (cmake --build $BUILD --target lintel_vivid_vm_test)" >&2; exit 2; }
for tool in qemu-system-x86_64 busybox strings; do
  command -v "$tool" >/dev/null || { echo "vivid-vm: $tool is missing (scripts/install-deps.sh)" >&2; exit 2; }
done
mkdir -p "$VM"

# The kernel: whatever linux-image-amd64 depends on today, downloaded and unpacked once.
kernel_package() { apt-cache depends linux-image-amd64 2>/dev/null | awk '/Depends: linux-image-[0-9]/ {print $2; exit}'; }
KPKG=$(kernel_package)
if [ -z "$KPKG" ]; then  # package lists never fetched on this machine
  $( [ "$(id -u)" -ne 0 ] && echo sudo ) apt-get update -qq && KPKG=$(kernel_package)
fi
[ -n "$KPKG" ] || { echo "vivid-vm: apt does not know linux-image-amd64" >&2; exit 2; }
if [ ! -d "$VM/kernel/$KPKG" ]; then
  rm -rf "$VM/kernel" && mkdir -p "$VM/kernel/dl"
  (cd "$VM/kernel/dl" && apt-get download "$KPKG" >/dev/null 2>&1) ||
    { echo "vivid-vm: cannot download $KPKG" >&2; exit 2; }
  dpkg-deb -x "$VM"/kernel/dl/*.deb "$VM/kernel/$KPKG"
  rm -rf "$VM/kernel/dl"
fi
KROOT=$VM/kernel/$KPKG
VMLINUZ=$(ls "$KROOT"/boot/vmlinuz-*)
MODDIR=$(ls -d "$KROOT"/lib/modules/*)

# vivid and what it needs, in load order (from each module's own depends= field).
declare -A SEEN=()
ORDER=()
modpath() { find "$MODDIR/kernel" -name "$1.ko" -o -name "$1.ko.xz" | head -1; }
visit() {
  local name=$1 path deps
  [ -n "${SEEN[$name]:-}" ] && return
  SEEN[$name]=1
  path=$(modpath "$name")
  [ -n "$path" ] || { echo "vivid-vm: module $name not in $KPKG" >&2; exit 2; }
  deps=$(strings "$path" | sed -n 's/^depends=//p' | tr ',' ' ')
  for d in $deps; do visit "$(echo "$d" | tr '_' '-')"; done
  ORDER+=("$path")
}
visit vivid

# The initramfs: busybox, the modules, the test binary and the shared libraries it loads.
ROOT=$VM/initramfs
rm -rf "$ROOT" && mkdir -p "$ROOT"/{bin,dev,proc,sys,tmp,lib/modules}
cp "$(command -v busybox)" "$ROOT/bin/busybox"
for applet in sh mount insmod rmmod poweroff sleep cat echo ls; do ln -sf busybox "$ROOT/bin/$applet"; done
LOAD=""
for m in "${ORDER[@]}"; do
  base=$(basename "$m")
  case $base in *.xz) xz -dc "$m" >"$ROOT/lib/modules/${base%.xz}"; base=${base%.xz} ;; *) cp "$m" "$ROOT/lib/modules/" ;; esac
  LOAD+="insmod /lib/modules/$base || echo 'vivid-vm: insmod $base failed'"$'\n'
done
cp "$TEST" "$ROOT/bin/vmtest"
for lib in $(ldd "$TEST" | awk '/=> \// {print $3} /^\s*\/lib/ {print $1}'); do
  mkdir -p "$ROOT$(dirname "$lib")" && cp -L "$lib" "$ROOT$lib"
done
# The dynamic loader where the binary's interpreter path points.
INTERP=$(ldd "$TEST" | awk '/ld-linux/ {print $1}')
mkdir -p "$ROOT$(dirname "$INTERP")" && cp -L "$INTERP" "$ROOT$INTERP"

cat >"$ROOT/init" <<INIT
#!/bin/sh
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
$LOAD
echo "vivid-vm: modules loaded"; ls /dev/video* 2>/dev/null
/bin/vmtest --gtest_color=no ${VM_GTEST_ARGS:-}
echo "LINTEL_VM_RESULT=\$?"
poweroff -f
INIT
chmod +x "$ROOT/init"
(cd "$ROOT" && find . | busybox cpio -o -H newc 2>/dev/null | gzip -1) >"$VM/initramfs.gz"

echo "vivid-vm: booting $KPKG with ${#ORDER[@]} modules (qemu, TCG, timeout ${TIMEOUT}s)"
LOG=$VM/console.log
set +e
timeout "$TIMEOUT" qemu-system-x86_64 -accel tcg -m 1024 -smp 1 -nographic -no-reboot \
  -kernel "$VMLINUZ" -initrd "$VM/initramfs.gz" \
  -append "console=ttyS0 quiet loglevel=3 panic=-1" </dev/null 2>&1 | tee "$LOG" |
  grep -v -E '^\s*$' | sed -u 's/\r$//'
set -e
# vivid's control list as the driver gave it (refreshes tests/fixtures/vivid_controls.json
# when copied there by hand).
sed -n 's/^LINTEL_CONTROLS_JSON=//p' "$LOG" | tr -d '\r' | head -1 >"$VM/vivid_controls.json"
RESULT=$(sed -n 's/.*LINTEL_VM_RESULT=\([0-9]*\).*/\1/p' "$LOG" | tail -1)
if [ -z "$RESULT" ]; then
  echo "vivid-vm: the VM did not report a result (timeout or crash); console in $LOG" >&2
  exit 1
fi
exit "$RESULT"

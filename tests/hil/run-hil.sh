#!/usr/bin/env bash
# The hardware-in-the-loop test (ctest -L hil): builds an initramfs from the
# build tree's handctl, handsim-pucks and drivers_tests (plus busybox, ip,
# candump, chrt and their libraries), boots Debian 12's stock kernel on it in
# qemu-system-x86_64 with no network, lets tests/hil/guest-init.sh run the
# firmware over a real kernel vcan0, and checks the console and CAN logs with
# check_hil.py. Fails loudly when qemu or the kernel cannot be had.
# usage: run-hil.sh HANDCTL HANDSIM_PUCKS DRIVERS_TESTS HANDCTL_YAML MODELS_DIR WORK_DIR
#                   KERNEL_CACHE
set -euo pipefail

handctl=$1 pucks=$2 drivers_tests=$3 shipped_config=$4 models=$5 work=$6 cache=$7
here=$(cd "$(dirname "$0")" && pwd)
started=$(date +%s)

fail() {
  echo "HIL FAIL: $*" >&2
  exit 1
}

command -v qemu-system-x86_64 > /dev/null ||
  fail "qemu-system-x86_64 not found: run toolchain/install-deps.sh (package qemu-system-x86)"
for tool in cpio gzip busybox candump ip chrt python3; do
  command -v "$tool" > /dev/null || fail "$tool not found: run toolchain/install-deps.sh"
done
[ -f /bin/busybox ] && file -L /bin/busybox | grep -q 'statically linked' ||
  fail "/bin/busybox is not the static one: install busybox-static"
for binary in "$handctl" "$pucks" "$drivers_tests"; do
  [ -x "$binary" ] || fail "$binary is not built"
done

kernel_version=$("$here/fetch-kernel.sh" "$cache") ||
  fail "could not download Debian's stock kernel into $cache (apt-get update? network?)"
echo "hil: kernel $kernel_version (cached in $cache)"

rm -rf "$work"
root=$work/root
mkdir -p "$root"/{bin,sbin,usr/bin,usr/sbin,lib/modules,hil,log,proc,sys,dev,tmp,run}

# A binary and every shared library ldd lists (the loader included).
copy_with_libraries() {
  local binary=$1 destination=$2
  cp -L "$binary" "$root$destination/"
  # Debug info would make the image (and its unpacking) several times larger.
  strip --strip-debug "$root$destination/$(basename "$binary")"
  ldd "$binary" | grep -o '/[^ ]*' | while read -r library; do
    cp -L --parents "$library" "$root/"
  done
}

cp /bin/busybox "$root/bin/busybox"
copy_with_libraries "$(command -v ip)" /usr/sbin
copy_with_libraries "$(command -v candump)" /usr/bin
copy_with_libraries "$(command -v chrt)" /usr/bin
copy_with_libraries "$handctl" /usr/bin
copy_with_libraries "$pucks" /usr/bin
copy_with_libraries "$drivers_tests" /usr/bin
cp "$cache"/modules/*.ko "$root/lib/modules/"
cp "$here/guest-init.sh" "$root/init"
# The scripted user's scenario (handsim-pucks --scenario); /run/button is the
# link the emulator makes to its uinput button.
cp "$here/grasp.yaml" "$root/hil/grasp.yaml"
# Build-tree binaries look for the hand and object models at this absolute path.
mkdir -p "$root$models"
cp -r "$models/." "$root$models/"

# The shipped configuration with only the device paths changed.
sed -e 's/^  interface: can0\( .*\)\?$/  interface: vcan0/' \
  -e 's#^  port: /dev/ttyUSB0\( .*\)\?$#  port: /run/tracker#' \
  -e 's#^  device: /dev/input/by-id/usb-button-event-kbd\( .*\)\?$#  device: /run/button#' \
  "$shipped_config" > "$root/hil/hil.yaml"
for expected in 'interface: vcan0' 'port: /run/tracker' 'device: /run/button'; do
  grep -q "^  $expected\$" "$root/hil/hil.yaml" ||
    fail "$shipped_config changed: could not set '$expected' for the HIL configuration"
done

(cd "$root" && find . | cpio -o -H newc --quiet) | gzip -1 > "$work/initrd.gz"
echo "hil: initramfs $(du -h "$work/initrd.gz" | cut -f1) in $(($(date +%s) - started)) s"

# TCG with a virtual instruction clock (-icount): guest time advances with the
# instructions the guest runs (2^0 ns each: a 1000 MIPS machine), not with host
# time, so a loaded host slows the test down but cannot make the firmware miss
# its deadlines; idle guest time is skipped (sleep=off). Not slower: the
# planner's closing test has a 20 ms time budget (closing_config.hpp); on a
# 250 MIPS guest (shift=2) 536 closings in a minute accepted no grasp, at
# 1000 MIPS the first grasp is accepted about 0.5 s after arming. One vCPU: with two,
# -icount hangs at boot (qemu 7.2 round-robin TCG). KVM is not used: it
# needs /dev/kvm, and on the machine this was developed on a KVM guest hangs after
# "Booting from ROM" although /dev/kvm opens. HAND_HIL_ACCEL=kvm opts in where
# it works (real time, host load matters again).
if [ "${HAND_HIL_ACCEL:-tcg}" = kvm ]; then
  accel=(-accel kvm)
else
  accel=(-accel tcg,thread=single -icount shift=0,sleep=off)
fi
echo "hil: booting qemu-system-x86_64 (${accel[*]}, -smp 1, no network)"

# preempt=full: Debian builds PREEMPT_DYNAMIC and boots voluntary preemption;
# full preemption keeps the FIFO RT loop's wake-up latency low on one vCPU.
boot_started=$(date +%s)
# 480 s: the guest's run took 165-180 s of host time at 4d27c5f (its planner
# waits for a lift test before showing a grasp, seconds under TCG), and a
# machine on a slow day is about 2x slower.
set +e
timeout --kill-after=5 480 qemu-system-x86_64 \
  "${accel[@]}" -cpu max -smp 1 -m 1024 -nic none -no-reboot \
  -nographic -serial mon:stdio -serial "file:$work/archive.b64" \
  -kernel "$cache/vmlinuz" -initrd "$work/initrd.gz" \
  -append "console=ttyS0 panic=-1 quiet loglevel=1 preempt=full" \
  < /dev/null > "$work/console.log" 2>&1
qemu_rc=$?
set -e
echo "hil: guest ran $(($(date +%s) - boot_started)) s (qemu exit $qemu_rc); console log $work/console.log"
[ $qemu_rc -eq 0 ] || {
  tail -n 40 "$work/console.log"
  fail "qemu did not finish (exit $qemu_rc; 124 = timed out after 480 s)"
}

mkdir -p "$work/log"
base64 -di < "$work/archive.b64" | tar -xzf - -C "$work/log" ||
  fail "no log archive from the guest (see $work/console.log)"
python3 "$here/check_hil.py" "$work/console.log" "$work/log" "$root/hil/hil.yaml"
echo "hil: total $(($(date +%s) - started)) s"

#!/usr/bin/env bash
# Downloads Debian 12's current stock amd64 kernel (the package
# linux-image-amd64 depends on) with apt-get download and unpacks it with
# dpkg -x into CACHE_DIR (no install). Prints the unpacked kernel's version.
# Keeps only what the HIL guest boots: vmlinuz, the kernel config and the
# modules it loads (CAN, vcan, evdev, uinput for the scripted user's button).
# Idempotent: a stamp names the package and the modules kept.
# usage: fetch-kernel.sh CACHE_DIR
set -euo pipefail

cache_dir=${1:?usage: fetch-kernel.sh CACHE_DIR}
mkdir -p "$cache_dir"

current_kernel_package() {
  apt-cache depends linux-image-amd64 2>/dev/null |
    sed -n 's/^ *Depends: \(linux-image-[0-9][^ ]*-amd64\)$/\1/p' | head -n 1
}
package=$(current_kernel_package)
if [ -z "$package" ]; then
  # A fresh container may have no package lists yet.
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq >&2 || true
  package=$(current_kernel_package)
fi
if [ -z "$package" ]; then
  echo "fetch-kernel: apt-cache knows no linux-image-amd64 dependency (run apt-get update?)" >&2
  exit 1
fi
version=${package#linux-image-}
modules="net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko \
drivers/net/can/vcan.ko drivers/input/evdev.ko drivers/input/misc/uinput.ko"
stamp="$package $modules"

if [ "$(cat "$cache_dir/stamp" 2>/dev/null)" = "$stamp" ] && [ -f "$cache_dir/vmlinuz" ]; then
  echo "$version"
  exit 0
fi

rm -rf "$cache_dir/root" "$cache_dir/modules" "$cache_dir"/*.deb "$cache_dir/stamp"
# apt-get download writes into the current folder; _apt may not be able to
# write there, which only costs a warning.
(cd "$cache_dir" && apt-get download -q "$package" >&2)
dpkg -x "$cache_dir"/"$package"_*.deb "$cache_dir/root"
rm -f "$cache_dir"/*.deb
root=$cache_dir/root
kernel=$root/lib/modules/$version/kernel
mkdir -p "$cache_dir/modules"
cp "$root/boot/vmlinuz-$version" "$cache_dir/vmlinuz"
cp "$root/boot/config-$version" "$cache_dir/config"
for module in $modules; do
  # Stock Debian 12 modules are uncompressed; later kernels ship .ko.xz,
  # which busybox insmod cannot load: decompress them here.
  if [ -f "$kernel/$module" ]; then
    cp "$kernel/$module" "$cache_dir/modules/"
  elif [ -f "$kernel/$module.xz" ]; then
    xz -dc "$kernel/$module.xz" > "$cache_dir/modules/$(basename "$module")"
  else
    echo "fetch-kernel: $package has no $module" >&2
    exit 1
  fi
done
rm -rf "$root"
echo "$stamp" > "$cache_dir/stamp"
echo "$version"

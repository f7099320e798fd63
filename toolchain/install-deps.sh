#!/usr/bin/env bash
# Installs (with apt-get, Debian 12) everything the build, the tests, the cross
# builds and the HIL test need. Idempotent: quiet and fast when all is present.
set -euo pipefail

host_packages=(
  build-essential cmake ninja-build pkg-config ccache file
  libeigen3-dev libode-dev libccd-dev libqhull-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libboost-dev libyaml-cpp-dev liburdfdom-dev libtinyxml2-dev libassimp-dev
  nlohmann-json3-dev libcli11-dev
  clang libclang-rt-14-dev clang-format clang-tidy
  qemu-user qemu-system-x86 busybox-static can-utils iproute2 cpio kmod rt-tests
  python3 xz-utils util-linux
  g++-aarch64-linux-gnu g++-arm-linux-gnueabihf dpkg-dev
)

missing=()
for package in "${host_packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi

echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null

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
  nodejs chromium time
  g++-aarch64-linux-gnu g++-arm-linux-gnueabihf dpkg-dev
)

missing=()
for package in "${host_packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
# Debian's own nodejs comes without npm (a package of its own); some images'
# nodejs has it built in.
if ! command -v npm >/dev/null; then
  echo "install-deps: installing npm" >&2
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends npm >/dev/null
fi

# The HTML report's web packages (planner/report: three.js, uPlot, esbuild,
# puppeteer-core), exactly as package-lock.json pins them; again only when
# the lock file changed since the last install.
report_dir=$(dirname "$0")/../planner/report
if [ ! -f "$report_dir/node_modules/.package-lock.json" ] ||
  [ "$report_dir/package-lock.json" -nt "$report_dir/node_modules/.package-lock.json" ]; then
  echo "install-deps: npm ci in planner/report" >&2
  (cd "$report_dir" && npm ci --no-audit --no-fund --loglevel=error)
fi

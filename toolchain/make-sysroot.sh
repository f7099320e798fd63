#!/usr/bin/env bash
# Builds the target sysroot for a cross build: downloads Debian's arm64/armhf
# packages of every library the project links (with their runtime dependency
# closure) and unpacks them with `dpkg -x` into DIR. It never installs target
# packages: `apt-get install libode-dev:arm64` would remove the host's
# libode-dev, because the two are not co-installable.
#
# Usage: toolchain/make-sysroot.sh arm64|armhf DIR
# Idempotent: a stamp file in DIR records this script's hash, DIR and the
# package list; a second run with the same ones does nothing.
set -euo pipefail

if [ $# -ne 2 ]; then
  echo "usage: $0 arm64|armhf DIR" >&2
  exit 2
fi
arch=$1
sysroot=$2
case "$arch" in
  arm64 | armhf) ;;
  *)
    echo "make-sysroot: unknown architecture '$arch' (expected arm64 or armhf)" >&2
    exit 2
    ;;
esac

# What the project links, as Debian names it. Architecture-independent
# packages (headers only) are named without a qualifier.
arch_packages=(
  libode-dev libccd-dev libqhull-dev libyaml-cpp-dev liburdfdom-dev libtinyxml2-dev
  libassimp-dev zlib1g-dev libgtest-dev libgmock-dev libboost-dev
)
all_packages=(libeigen3-dev nlohmann-json3-dev libcli11-dev googletest liburdfdom-headers-dev)

# The C and C++ runtimes come from the Debian cross toolchain
# (/usr/<triplet>, packages libc6-<arch>-cross, libstdc++-12-dev-<arch>-cross);
# a second copy in the sysroot would shadow them.
toolchain_provided='^(libc6|libc6-dev|libc-dev-bin|libgcc-s1|libgcc-[0-9]+-dev|gcc-[0-9]+-base|libstdc\+\+6|libstdc\+\+-[0-9]+-dev|linux-libc-dev|libasan[0-9]+|libtsan[0-9]+|liblsan[0-9]+|libhwasan[0-9]+|libubsan[0-9]+|libitm[0-9]+|libatomic[0-9]+|libgomp[0-9]+|libcrypt1|libcrypt-dev|libnsl2|libnsl-dev|libtirpc3|libtirpc-dev|libtirpc-common|rpcsvc-proto|libkrb5-3|libkrb5support0|libk5crypto3|libgssapi-krb5-2|libcom-err2|libkeyutils1|libssl3)$'

stamp=$sysroot/.sysroot-stamp
# The sysroot's absolute path is part of the stamp: the CMake files are
# rewritten to it (below), so a moved sysroot is rebuilt.
sysroot=$(realpath -m "$sysroot")
wanted="$(sha256sum <"$0" | cut -c1-16) $arch $sysroot ${arch_packages[*]} ${all_packages[*]}"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$wanted" ]; then
  exit 0
fi

as_root=()
if [ "$(id -u)" -ne 0 ]; then
  as_root=(sudo)
fi

# The package lists of the target architecture are needed once.
if ! dpkg --print-foreign-architectures | grep -qx "$arch"; then
  echo "make-sysroot: adding dpkg architecture $arch" >&2
  "${as_root[@]}" dpkg --add-architecture "$arch"
  "${as_root[@]}" apt-get update -qq
elif ! apt-cache show "libode-dev:$arch" >/dev/null 2>&1; then
  "${as_root[@]}" apt-get update -qq
fi

roots=()
for package in "${arch_packages[@]}"; do roots+=("$package:$arch"); done
roots+=("${all_packages[@]}")

# Dependency closure (Depends and Pre-Depends only). apt-cache prints virtual
# packages in <angle brackets> and host-architecture packages unqualified;
# keep target-architecture packages and the architecture-independent ones.
mapfile -t entries < <(apt-cache depends --recurse --no-recommends --no-suggests --no-conflicts \
  --no-breaks --no-replaces --no-enhances "${roots[@]}" | grep -v '^ ' | grep -v '^<' | sort -u)
# Unqualified entries are either architecture-independent or host packages;
# one apt-cache call tells which (each call re-reads the package lists).
mapfile -t unqualified < <(printf '%s\n' "${entries[@]}" | grep -v ':')
arch_independent=$(apt-cache show --no-all-versions "${unqualified[@]}" 2>/dev/null |
  awk '/^Package: /{name=$2} /^Architecture: all$/{print name}' | sort -u)
closure=()
for entry in "${entries[@]}"; do
  name=${entry%%:*}
  if [[ "$entry" == *:* ]]; then
    [ "${entry#*:}" = "$arch" ] || continue
  else
    grep -qxF "$entry" <<<"$arch_independent" || continue
  fi
  if [[ "$name" =~ $toolchain_provided ]]; then
    continue
  fi
  closure+=("$entry")
done

if [ ${#closure[@]} -eq 0 ]; then
  echo "make-sysroot: no packages resolved for $arch; is the $arch package list present (apt-get update)?" >&2
  exit 1
fi

debs=$sysroot/.debs
mkdir -p "$debs"
# Packages already downloaded (an earlier run, another sysroot path) are kept.
to_download=()
for entry in "${closure[@]}"; do
  name=${entry%%:*}
  if ! compgen -G "$debs/${name}_*.deb" >/dev/null; then
    to_download+=("$entry")
  fi
done
if [ ${#to_download[@]} -gt 0 ]; then
  echo "make-sysroot: downloading ${#to_download[@]} $arch packages into $debs" >&2
  (cd "$debs" && apt-get download -qq "${to_download[@]}") 2> >(grep -v "unsandboxed as root" >&2)
fi

find "$sysroot" -mindepth 1 -maxdepth 1 ! -name .debs -exec rm -rf {} +
for deb in "$debs"/*.deb; do
  dpkg -x "$deb" "$sysroot"
done

# Some -dev packages ship absolute symbolic links (libz.so -> /lib/<triplet>/...);
# inside the sysroot they must point into the sysroot, not at the host.
while IFS= read -r -d '' link; do
  target=$(readlink "$link")
  if [[ "$target" == /* ]]; then
    ln -sfnr "$sysroot$target" "$link"
  fi
done < <(find "$sysroot" -path "$debs" -prune -o -type l -print0)

# Debian's CMake package files hard-code /usr paths (urdfdom adds
# -I/usr/include, assimp links /usr/lib/<triplet>/libz.so, draco's targets are
# absolute). Seen from a cross build those name the host's files, so point
# them into the sysroot.
case "$arch" in
  arm64) triplet=aarch64-linux-gnu ;;
  armhf) triplet=arm-linux-gnueabihf ;;
esac
mapfile -d '' cmake_files < <(find "$sysroot/usr/lib/$triplet" "$sysroot/usr/share" \
  -path '*/cmake/*' -name '*.cmake' -print0)
sed -i -E "s#([\";( :])/usr(/include|/lib|\")#\1$sysroot/usr\2#g" "${cmake_files[@]}"

# A library they reference that is part of the cross toolchain (librt.a in
# assimp's link interface) is linked from there.
grep -ohE "$sysroot/usr/lib/$triplet/lib[A-Za-z0-9_+.-]+\.(a|so)" "${cmake_files[@]}" | sort -u |
  while read -r library; do
    if [ ! -e "$library" ] && [ -e "/usr/$triplet/lib/${library##*/}" ]; then
      ln -s "/usr/$triplet/lib/${library##*/}" "$library"
    fi
  done

echo "$wanted" >"$stamp"
echo "make-sysroot: $arch sysroot ready in $sysroot" >&2

#!/usr/bin/env bash
# Checks the controller's Debian package before it goes to the prosthesis
# computer: the files it must hold (the configured hand model among them), its
# architecture, and that its Depends line
# names real Debian packages of that architecture which provide every shared
# library the binaries need.
#
# Usage: toolchain/check-package.sh PACKAGE.deb ARCH [SYSROOT]
# SYSROOT (from toolchain/make-sysroot.sh) maps each needed shared library to
# the Debian package that ships it; without it that check is skipped, saying so.
set -euo pipefail

if [ $# -lt 2 ] || [ $# -gt 3 ]; then
  echo "usage: $0 PACKAGE.deb ARCH [SYSROOT]" >&2
  exit 2
fi
deb=$1
arch=$2
sysroot=${3:-}
if [ ! -f "$deb" ]; then
  echo "check-package: $deb: no such package file" >&2
  exit 1
fi

failures=0
fail() {
  echo "check-package: $deb: $*" >&2
  failures=$((failures + 1))
}

contents=$(dpkg-deb -c "$deb")
for required in ./usr/bin/handctl ./etc/handctl/handctl.yaml ./lib/systemd/system/handctl.service \
                ./usr/share/handctl/models/; do
  if ! awk '{print $6}' <<<"$contents" | grep -qxF "$required"; then
    fail "missing $required"
  fi
done

package_arch=$(dpkg-deb -f "$deb" Architecture)
[ "$package_arch" = "$arch" ] || fail "architecture is '$package_arch', expected '$arch'"

# The unit must grant what a real-time process needs.
unit=$(dpkg-deb --fsys-tarfile "$deb" | tar -xO ./lib/systemd/system/handctl.service 2>/dev/null || true)
for grant in LimitRTPRIO= LimitMEMLOCK= CPUAffinity=; do
  grep -q "^$grant" <<<"$unit" || fail "handctl.service does not set $grant"
done

# The packaged configuration's hand model must be in the package where the
# installed handctl looks for it (hand.models_dir, else
# <bin>/../share/handctl/models), with the URDF its description names.
config=$(dpkg-deb --fsys-tarfile "$deb" | tar -xO ./etc/handctl/handctl.yaml 2>/dev/null || true)
hand_model=$(sed -n 's/^  model: *\([^ #]*\).*/\1/p' <<<"$config" | head -1)
models_dir=$(sed -n 's/^  models_dir: *\([^ #]*\).*/\1/p' <<<"$config" | head -1)
models_dir=${models_dir:-/usr/share/handctl/models}
case "$hand_model" in
  "") fail "etc/handctl/handctl.yaml has no hand.model" ;;
  *.yaml | *.yml | *.urdf) hand_file="" ;;  # a file of the user's; not ours to check
  *) hand_file=$models_dir/hands/$hand_model/$hand_model.yaml ;;
esac
if [ -n "${hand_file:-}" ]; then
  if ! awk '{print $6}' <<<"$contents" | grep -qxF ".$hand_file"; then
    fail "hand.model '$hand_model' needs $hand_file, which the package does not hold"
  else
    urdf=$(dpkg-deb --fsys-tarfile "$deb" | tar -xO ".$hand_file" | sed -n 's/^urdf: *\([^ #]*\).*/\1/p')
    case "$urdf" in
      package://* | file://* | /*) ;;  # resolved elsewhere at run time
      *)
        awk '{print $6}' <<<"$contents" | grep -qxF ".$(dirname "$hand_file")/$urdf" ||
          fail "$hand_file names urdf '$urdf', which the package does not hold"
        ;;
    esac
  fi
fi

# Depends: each name must be a real package of the target architecture.
depends=$(dpkg-deb -f "$deb" Depends | tr ',' '\n' | sed -E 's/\(.*\)//; s/^ +//; s/ +$//' | grep -v '^$')
# One apt-cache call for all (each call re-reads the package lists).
mapfile -t depends_qualified < <(sed "s/\$/:$arch/" <<<"$depends")
known=$(apt-cache show --no-all-versions "${depends_qualified[@]}" 2>/dev/null | sed -n 's/^Package: //p' || true)
for package in $depends; do
  if ! grep -qxF "$package" <<<"$known"; then
    fail "Depends names '$package', which is not a Debian $arch package"
  fi
done

# Every shared library the binaries need must come from the C/C++ runtime or
# from a package in Depends.
if [ -z "$sysroot" ]; then
  echo "check-package: no sysroot given; not checking Depends against the binaries' libraries" >&2
elif [ ! -d "$sysroot/.debs" ]; then
  fail "$sysroot/.debs not found; make it with toolchain/make-sysroot.sh $arch $sysroot"
else
  unpacked=$(mktemp -d)
  trap 'rm -rf "$unpacked"' EXIT
  dpkg-deb -x "$deb" "$unpacked"
  needed=$(find "$unpacked/usr/bin" -type f -exec readelf -d {} + 2>/dev/null |
           sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | sort -u)
  for soname in $needed; do
    case "$soname" in
      libc.so.* | libm.so.* | libstdc++.so.* | libgcc_s.so.* | ld-linux*) continue ;;
    esac
    provider=""
    for candidate in "$sysroot"/.debs/*.deb; do
      if dpkg-deb -c "$candidate" | awk '{print $6}' | grep -q "/$soname\$"; then
        provider=$(dpkg-deb -f "$candidate" Package)
        break
      fi
    done
    if [ -z "$provider" ]; then
      fail "binaries need $soname, which no package in $sysroot/.debs ships"
    elif ! grep -qxF "$provider" <<<"$depends"; then
      fail "binaries need $soname from $provider, which Depends does not list"
    fi
  done
fi

if [ "$failures" -ne 0 ]; then
  echo "check-package: $deb: $failures problem(s)" >&2
  exit 1
fi
echo "check-package: $deb: $arch, $(wc -l <<<"$contents") entries, Depends: $(echo $depends | tr ' ' ',')"

#!/usr/bin/env bash
# Every test: install what is missing, build the host preset and run all its
# tests (unit, integration, scenario, HIL, build rules), then the
# threads-labelled tests under ThreadSanitizer and the libFuzzer targets for a
# bounded time each. Extra arguments go to the host ctest run.
#
# Set HAND_TEST_ASAN=1 to also run the unit and integration tests under
# AddressSanitizer + UBSan (host-asan preset); CI leaves it off to stay within
# its time budget (see README, "Cross-building and deploying").
set -euo pipefail
cd "$(dirname "$0")/.."

phase_start_s=$(date +%s)
phase_done() {
  local now_s
  now_s=$(date +%s)
  echo "test-all: $1 took $((now_s - phase_start_s)) s"
  phase_start_s=$now_s
}

# The test executables (hand_add_gtest names the target after the
# executable) that hold tests with label $2 in build folder $1.
targets_with_label() {
  ctest --test-dir "$1" -N -V -L "$2" 2>/dev/null |
    sed -n 's/^.*Test command: \([^ ]*\).*$/\1/p' | xargs -r -n1 basename | sort -u
}

./toolchain/install-deps.sh
phase_done "dependencies"

# Formatting first (no build needed): every C++ source as .clang-format says.
./toolchain/lint.sh --format-only
phase_done "clang-format check"

cmake --preset host >/dev/null
cmake --build --preset host
ctest --preset host -j2 "$@"
phase_done "host build and tests"

# clang-tidy's curated checks on the product's sources (toolchain/lint.sh;
# the host build made the compile database and generated headers it reads).
./toolchain/lint.sh build
phase_done "lint (clang-format, clang-tidy)"

# ThreadSanitizer: only the executables that hold threads-labelled tests are
# built; the list comes from the host build.
mapfile -t tsan_targets < <(targets_with_label build threads)
if [ ${#tsan_targets[@]} -eq 0 ]; then
  echo "test-all: no threads-labelled tests yet; ThreadSanitizer run skipped"
else
  cmake --preset host-tsan >/dev/null
  cmake --build --preset host-tsan --target "${tsan_targets[@]}"
  ctest --preset host-tsan -j2
  phase_done "ThreadSanitizer (${#tsan_targets[@]} executables)"
fi

# libFuzzer: clang builds only the fuzz targets and what they link, so clang
# never has to compile (and warn about) the rest of the tree.
cmake --preset host-fuzz >/dev/null
cmake --build --preset host-fuzz --target hand_fuzzers
fuzz_count=$(ctest --test-dir build/host-fuzz -N -L fuzz | sed -n 's/^Total Tests: //p')
if [ "${fuzz_count:-0}" -eq 0 ]; then
  echo "test-all: no fuzz targets yet; fuzzing skipped"
else
  ctest --test-dir build/host-fuzz -L fuzz -j2 --output-on-failure
fi
phase_done "fuzzing (${fuzz_count:-0} targets, 20 s each)"

if [ "${HAND_TEST_ASAN:-0}" = 1 ]; then
  cmake --preset host-asan >/dev/null
  cmake --build --preset host-asan
  ctest --preset host-asan -j2 -L 'unit|integration'
  phase_done "AddressSanitizer unit and integration tests"
fi

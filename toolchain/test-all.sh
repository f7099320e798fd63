#!/usr/bin/env bash
# Every test: install what is missing, build the host preset and run all its
# tests (unit, integration, scenario, HIL, build rules), then the
# threads-labelled tests under ThreadSanitizer and the libFuzzer targets for a
# bounded time each. Extra arguments go to the host ctest run.
#
# Then the unit and integration tests under AddressSanitizer + UBSan (and
# LeakSanitizer, part of ASan) in the host-asan preset, building only their
# executables and the binaries their scripts run; HAND_TEST_ASAN=0 skips it.
set -euo pipefail
cd "$(dirname "$0")/.."

phase_start_s=$(date +%s)
phase_done() {
  local now_s
  now_s=$(date +%s)
  echo "test-all: $1 took $((now_s - phase_start_s)) s"
  phase_start_s=$now_s
}

# The build targets that tests with label $2 in build folder $1 run: the
# test executables (hand_add_gtest names the target after the executable)
# and any project binary a test script is given, kept only if the build
# knows a target of that name.
targets_with_label() {
  comm -12 \
    <(ctest --test-dir "$1" -N -V -L "$2" 2>/dev/null | sed -n 's/^.*Test command: //p' |
      tr ' ' '\n' | tr -d '"' | grep -E "^$(realpath "$1")/(bin|tests/bin)/" |
      xargs -r -n1 basename | sort -u) \
    <(ninja -C "$1" -t targets all 2>/dev/null | sed -n 's/^\([^: ]*\): .*$/\1/p' | sort -u)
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

# RealtimeSoak is a minute on the real clock: under ASan the simulated devices
# fell behind wall time on CI (37.8 s simulated in 50.4 s, a puck's replies
# late, the controller rightly latched actuator_not_answering), which measures
# the sanitizer, not the firmware; the host build runs it, and ASan runs the
# same code in the lockstep sessions and the 3 s RealtimeSession.
asan_excluded='ClosingReference\.|PostureValidity\.AgreesWith|ThinPartSolutions\.|ThirdPartyBarrettClosing\.|grasp_tool_plan_deterministic|RealtimeSoak\.'
if [ "${HAND_TEST_ASAN:-1}" = 1 ]; then
  mapfile -t asan_targets < <(targets_with_label build 'unit|integration'; echo handsim)
  cmake --preset host-asan >/dev/null
  cmake --build --preset host-asan --target "${asan_targets[@]}"
  # The session and the planner as a user runs them, for leaks: LeakSanitizer
  # reports any at exit (a non-zero status fails this script).
  build/host-asan/bin/handsim run --quiet --report build/host-asan/handsim-report.json \
    --html build/host-asan/handsim-report.html >/dev/null
  build/host-asan/bin/grasp-tool plan --hand barrett --object mug --seed 1 --time-limit 2 >/dev/null
  # The long statistical planner checks run in the host build only: under
  # ASan they take about ten times as long (ClosingReference 18 s -> 179 s,
  # PostureValidity's random postures 10 s -> 117 s, measured here), and the
  # code they drive (closer, contacts, validity) runs under ASan in the other
  # closing, lift and planner tests.
  ctest --preset host-asan -j2 -L 'unit|integration' --output-on-failure \
    -E "$asan_excluded"
  phase_done "AddressSanitizer + UBSan + LeakSanitizer (${#asan_targets[@]} executables)"
fi

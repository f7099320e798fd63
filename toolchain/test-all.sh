#!/usr/bin/env bash
# Every test: install what is missing, build the host preset and run all its
# tests (unit, integration, scenario, HIL, bounded fuzzing, build rules).
set -euo pipefail
cd "$(dirname "$0")/.."

./toolchain/install-deps.sh
cmake --preset host >/dev/null
cmake --build --preset host
ctest --preset host -j2 "$@"

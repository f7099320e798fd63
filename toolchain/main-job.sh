#!/usr/bin/env bash
# The main job: install what is missing, build the host preset, and run the
# simulated interactive grasping session (handsim run). Extra arguments go to
# `handsim run`.
set -euo pipefail
cd "$(dirname "$0")/.."

./toolchain/install-deps.sh
cmake --preset host >/dev/null
cmake --build --preset host
exec ./build/bin/handsim run "$@"

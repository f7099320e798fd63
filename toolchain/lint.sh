#!/usr/bin/env bash
# Lint as CI enforces it: every C++ source formatted as .clang-format says,
# and the curated .clang-tidy checks (warnings are errors) on every source of
# the product (cli, firmware, planner, drivers, sim, hal; tests are left to the
# compiler's warnings, to keep CI within its budget). clang-tidy reads the
# compile database of a configured build folder: BUILD_DIR, default build
# (the host preset). --format-only stops after clang-format (no build needed).
# Exits non-zero on any finding.
#   usage: toolchain/lint.sh [--format-only] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
format_only=0
if [ "${1:-}" = --format-only ]; then
  format_only=1
  shift
fi
build_dir=${1:-build}

find cli firmware hal planner drivers sim tests \( -name '*.cpp' -o -name '*.hpp' \) -print0 |
  xargs -0 clang-format --dry-run --Werror
echo "lint: clang-format clean"
[ "$format_only" = 1 ] && exit 0

if [ ! -f "$build_dir/compile_commands.json" ]; then
  echo "lint: $build_dir/compile_commands.json missing: configure the build first" >&2
  exit 1
fi
# run-clang-tidy's file argument is a regex over the database's paths; the
# headers of these folders are checked through HeaderFilterRegex.
root=$(pwd)
log=$(mktemp)
trap 'rm -f "$log"' EXIT
if ! run-clang-tidy -p "$build_dir" -j "$(nproc)" -quiet \
  "^$root/(cli|firmware|planner|drivers|sim|hal)/" >"$log" 2>&1; then
  grep -aE "(error|warning): " "$log" | sed 's/\x1b\[[0-9;]*m//g' | sort -u >&2 || true
  echo "lint: clang-tidy found the problems above" >&2
  exit 1
fi
echo "lint: clang-tidy clean ($(grep -c "\"file\": \"$root/\(cli\|firmware\|planner\|drivers\|sim\|hal\)/" \
  "$build_dir/compile_commands.json") files)"

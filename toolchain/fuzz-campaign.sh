#!/usr/bin/env bash
# A long fuzzing run of one libFuzzer target (tests/fuzz/), for local
# campaigns beyond CI's 20 s per target: builds it in the host-fuzz preset
# (clang, ASan + UBSan), fuzzes for SECONDS or 10^7 executions, whichever
# comes first (issue 18's campaign; FUZZ_RUNS=N changes the count, -1 for
# no limit), with a corpus that persists
# between campaigns (build/host-fuzz/campaigns/TARGET/corpus, started from
# the checked-in seeds), and prints libFuzzer's final statistics
# (executions, edges covered, peak memory). A crash leaves its input in
# build/host-fuzz/campaigns/TARGET/ and the script fails: add that input to
# tests/fuzz/seeds/<target>/ once fixed, as a regression seed.
# Each input may take 30 s (the mesh target's child read has a 20 s limit).
# The environment passes through: mesh_file_fuzzer wants
# ASAN_OPTIONS=detect_leaks=0, as its CI test sets (Assimp leaks on some
# malformed files).
#   usage: toolchain/fuzz-campaign.sh TARGET SECONDS [JOBS]
#   e.g.   toolchain/fuzz-campaign.sh cannelloni_datagram_fuzzer 3600
#          ASAN_OPTIONS=detect_leaks=0 toolchain/fuzz-campaign.sh mesh_file_fuzzer 3600
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 2 ] || ! [[ $2 =~ ^[0-9]+$ ]]; then
  echo "usage: toolchain/fuzz-campaign.sh TARGET SECONDS [JOBS]" >&2
  echo "targets: $(sed -n 's/^ *hand_add_fuzzer(\([a-z_]*\).*/\1/p' tests/fuzz/CMakeLists.txt | tr '\n' ' ')" >&2
  exit 2
fi
target=$1
seconds=$2
jobs=${3:-1}
if ! grep -q "hand_add_fuzzer($target\$" tests/fuzz/CMakeLists.txt; then
  echo "fuzz-campaign: no fuzz target '$target' in tests/fuzz/CMakeLists.txt" >&2
  exit 2
fi
seeds=tests/fuzz/seeds/${target%_fuzzer}
cmake --preset host-fuzz >/dev/null
cmake --build --preset host-fuzz --target "$target"
work=build/host-fuzz/campaigns/$target
mkdir -p "$work/corpus"
corpora=("$work/corpus")
[ -d "$seeds" ] && corpora+=("$seeds")
parallel=()
# Several jobs: libFuzzer forks them and writes each one's log to fuzz-N.log.
[ "$jobs" -gt 1 ] && parallel=(-jobs="$jobs" -workers="$jobs")
echo "fuzz-campaign: $target for $seconds s ($jobs job(s)), corpus $work/corpus"
/usr/bin/time -f "fuzz-campaign: %U s user CPU, %e s wall" \
  "build/host-fuzz/tests/fuzz/$target" -max_total_time="$seconds" -runs="${FUZZ_RUNS:-10000000}" \
  -timeout=30 -rss_limit_mb=2048 \
  -print_final_stats=1 "${parallel[@]}" -artifact_prefix="$work/" "${corpora[@]}"

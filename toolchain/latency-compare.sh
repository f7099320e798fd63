#!/usr/bin/env bash
# Wake-up latency of the RT loop against cyclictest (Debian rt-tests) on this
# machine, in one invocation: ROUNDS rounds of SECONDS seconds, cyclictest and
# `handctl latency` with the same period, scheduling policy, priority and
# CPU: those of the configuration's rt.rate_hz and threads.rt_loop. Both
# histograms (1 us bins) are merged over the rounds and read with the same
# percentile rule (upper edge of the bin where the cumulative count reaches
# the fraction). Prints per-round p99s, both distributions and the ratio of
# the p99 values (target <= 1.2).
#
# MODE concurrent (default) runs the two at the same time on the same CPU,
# so each sees the very same host and load hiccups; with a 2 ms period and a
# few microseconds of work each their wake-ups rarely meet (the per-round
# lines would show it). MODE sequential runs them back to back, the order
# alternating per round; on a loaded machine the load then differs between
# the two by more than the effect being measured (per-round p99s of 79 to
# 727 us were seen here).
#
# Usage: toolchain/latency-compare.sh [HANDCTL] [CONFIG] [SECONDS] [ROUNDS] [MODE]
# Defaults: build/bin/handctl, firmware/config/handctl.yaml, 10, 3, concurrent.
# Needs root or CAP_SYS_NICE for SCHED_FIFO; without it both run SCHED_OTHER.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
handctl=${1:-$here/build/bin/handctl}
config=${2:-$here/firmware/config/handctl.yaml}
seconds=${3:-10}
rounds=${4:-3}
mode=${5:-concurrent}
case "$mode" in
  sequential | concurrent) ;;
  *) echo "latency-compare: MODE must be sequential or concurrent, got '$mode'" >&2; exit 2 ;;
esac
for tool in "$handctl" "$(command -v cyclictest || true)"; do
  if [ -z "$tool" ] || [ ! -x "$tool" ]; then
    echo "latency-compare: needs $handctl and cyclictest (apt-get install rt-tests;" \
         "toolchain/install-deps.sh lists it)" >&2
    exit 2
  fi
done

# The controller's own timing: rt.rate_hz and threads.rt_loop (defaults as
# in firmware/include/firmware/thread_table.hpp).
rate_hz=$(awk '/^rt:/{in_rt=1; next} /^[^ #]/{in_rt=0} in_rt && /rate_hz:/{print $2; exit}' "$config")
rate_hz=${rate_hz:-500}
rt_line=$(grep -E '^ +rt_loop:' "$config" || true)
field() { sed -n "s/.*$1: *\\([a-z0-9]*\\).*/\\1/p" <<<"$rt_line"; }
policy=$(field policy); policy=${policy:-fifo}
priority=$(field priority); priority=${priority:-80}
cpu=$(field cpu); cpu=${cpu:-0}
interval_us=$(awk -v hz="$rate_hz" 'BEGIN{printf "%d", 1e6 / hz + 0.5}')

best_effort=()
if [ "$policy" = fifo ] && ! chrt -f "$priority" true 2>/dev/null; then
  echo "latency-compare: SCHED_FIFO $priority not permitted here; both run SCHED_OTHER" >&2
  policy=other
  best_effort=(--best-effort)
fi
if [ "$policy" = fifo ]; then
  cyclic_sched=(--policy=fifo -p "$priority")
else
  cyclic_sched=(--policy=other)
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run_cyclictest() {
  # -m: mlockall like handctl; it also holds /dev/cpu_dma_latency at 0 while
  # it runs, as it does by default.
  cyclictest -m -q -t 1 -a "$cpu" "${cyclic_sched[@]}" -i "$interval_us" -D "${seconds}s" \
    -h 8192 --histfile="$work/cyclictest.$1" >/dev/null
}
run_handctl() {
  "$handctl" latency --config "$config" --duration-s "$seconds" --histogram "$work/handctl.$1" \
    "${best_effort[@]}" >"$work/handctl.$1.out"
}

echo "latency-compare: $rounds x ${seconds}s each, $mode, period ${interval_us} us," \
     "SCHED_${policy^^} $( [ "$policy" = fifo ] && echo "priority $priority ")on CPU $cpu; $(uptime)"
for round in $(seq 1 "$rounds"); do
  if [ "$mode" = concurrent ]; then
    run_handctl "$round" &
    run_cyclictest "$round"
    wait
  elif [ $((round % 2)) -eq 1 ]; then
    run_cyclictest "$round"
    run_handctl "$round"
  else
    run_handctl "$round"
    run_cyclictest "$round"
  fi
done
grep -E '^(handctl latency|best effort|note|cpu wake-up)' "$work/handctl.1.out"

# Merged distribution of one tool: count, percentiles (upper bin edges) and
# the largest maximum, in microseconds.
distribution() {
  cat "$work/$1".${2:-[0-9]*} | awk -v name="$1" '
    /^# Histogram Overflows:/ { overflow += $4; next }
    /^# Max Latencies:/ { for (i = 4; i <= NF; ++i) if ($i + 0 > max) max = $i + 0; next }
    /^#/ { next }
    NF == 2 { bins[$1 + 0] += $2; total += $2; if ($1 + 0 > top) top = $1 + 0 }
    function pct(q,   need, sum, b) {
      need = q * (total + overflow); if (need > int(need)) need = int(need) + 1
      for (b = 0; b <= top; ++b) { sum += bins[b]; if (sum >= need && sum > 0) return (b + 1 < max ? b + 1 : max) }
      return max
    }
    END {
      printf "%-10s n=%d p50=%d p90=%d p99=%d p99.9=%d max=%d (us)\n", name, total + overflow,
             pct(0.5), pct(0.9), pct(0.99), pct(0.999), max
    }'
}
p99() { sed -n 's/.* p99=\([0-9]*\) .*/\1/p' <<<"$1"; }
for round in $(seq 1 "$rounds"); do
  echo "round $round: p99 cyclictest $(p99 "$(distribution cyclictest "$round")") us," \
       "handctl $(p99 "$(distribution handctl "$round")") us"
done
cyclic=$(distribution cyclictest)
loop=$(distribution handctl)
echo "$cyclic"
echo "$loop"
awk -v loop="$(p99 "$loop")" -v cyclic="$(p99 "$cyclic")" 'BEGIN {
  ratio = cyclic > 0 ? loop / cyclic : 0
  printf "p99 ratio handctl/cyclictest = %.2f (target <= 1.2)\n", ratio
}'

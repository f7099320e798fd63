#!/usr/bin/env bash
# The ten-minute real-time soak (issue 18): handsim runs
# models/scenarios/soak_ten_minutes.yaml on the real clock and threads, then
# this prints the figures from its report: resident memory over time and its
# growth after the first minute (the scenario expects <= 1 MiB), RT
# allocations after arming, wake-up latency p99 and max, overruns, and the
# planner's closings per minute. Not in CI (ten minutes); CI runs the
# one-minute version (scenario_realtime_soak_tests).
#   toolchain/soak-realtime.sh [HANDSIM] [REPORT.json]
set -euo pipefail
cd "$(dirname "$0")/.."
handsim=${1:-build/bin/handsim}
report=${2:-build/soak-realtime-report.json}

status=0
"$handsim" run models/scenarios/soak_ten_minutes.yaml --realtime --quiet --report "$report" ||
  status=$?
python3 - "$report" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
m, rt = r["memory"], r["rt"]
print("memory: RSS %.1f MiB at start, %.1f MiB max, growth after %.0f s: %s KiB" % (
    m["rss_kib_first"] / 1024, m["rss_kib_max"] / 1024, m["warm_up_s"],
    "%.0f" % m["rss_growth_after_warm_up_kib"] if m["rss_growth_after_warm_up_kib"] is not None else "-"))
print("memory samples (s, MiB):", " ".join("%.0f:%.1f" % (t, kib / 1024) for t, kib in m["samples_every_10_s"]))
print("rt: %d cycles, %d overruns, %d missed releases, allocations after arming %s" % (
    rt["cycles"], rt["overruns"], rt["missed_releases"], r.get("allocations_after_arm")))
print("rt: wake-up latency p99 %.1f us, p99.9 %.1f us, max %.1f us; compute p99.9 %.1f us" % (
    rt["wake_latency_ns"]["p99"] / 1e3, rt["wake_latency_ns"]["p99_9"] / 1e3,
    rt["wake_latency_ns"]["max"] / 1e3, rt["compute_ns"]["p99_9"] / 1e3))
print("planner closings per minute:", r["planner"]["closings_per_minute"])
print("controller:", r["controller"]["lifecycle"], r["controller"].get("fault_reason", ""))
print("expectations failed:", r["expectations_failed"] or "none")
PY
exit $status

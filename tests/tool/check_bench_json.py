#!/usr/bin/env python3
"""Runs `grasp-tool bench --json --quick` and checks its JSON: it parses, has
every figure key, each figure is a positive number or null and then named in
"missing", the stage-1 convergence figures say how many runs reached a
negative energy, and the machine block names the core count."""
import json
import subprocess
import sys

FIGURES = [
    "epsilon_fast_us_4c",
    "epsilon_qhull_us_4c",
    "epsilon_speedup_vs_qhull",
    "stage1_evals_per_s",
    "stage1_evals_per_s_mesh",
    "stage1_first_negative_steps_median",
    "stage1_first_negative_ms_median",
    "stage2_closings_per_s",
    "time_to_first_solution_s_median",
    "time_to_first_solution_s_p95",
    "lift_success_rate",
    "user_success_rate",
    "user_success_rate_seeds_off",
]
# Measured by modules that are in the tree: these must be numbers.
ALWAYS_MEASURED = FIGURES[:5]


def main():
    run = subprocess.run([sys.argv[1], "bench", "--json", "--quick"], capture_output=True,
                         text=True, timeout=540)
    if run.returncode != 0:
        sys.exit(f"grasp-tool bench exited {run.returncode}: {run.stderr}")
    report = json.loads(run.stdout)
    failures = []
    missing = report.get("missing")
    if not isinstance(missing, list):
        failures.append("no 'missing' list")
        missing = []
    for key in FIGURES:
        if key not in report:
            failures.append(f"key {key} absent")
            continue
        value = report[key]
        if value is None:
            if key not in missing:
                failures.append(f"{key} is null but not listed in 'missing'")
            if key in ALWAYS_MEASURED:
                failures.append(f"{key} is null although its module is in the tree")
        elif not isinstance(value, (int, float)) or value < 0:
            failures.append(f"{key} is not a number >= 0: {value!r}")
        elif key in missing:
            failures.append(f"{key} has a value but is listed in 'missing'")
    for key in ALWAYS_MEASURED:
        if isinstance(report.get(key), (int, float)) and report[key] <= 0:
            failures.append(f"{key} must be > 0, got {report[key]}")
    runs = report.get("stage1_first_negative_runs")
    if not isinstance(runs, str) or len(runs.split(" of ")) != 2:
        failures.append(f"stage1_first_negative_runs is not 'k of n': {runs!r}")
    for key in ("stage1_first_negative_steps_median", "stage1_first_negative_ms_median"):
        if key not in report.get("notes", {}):
            failures.append(f"{key} has no note saying how censored runs count")
    machine = report.get("machine", {})
    if not isinstance(machine.get("nproc"), int) or machine["nproc"] < 1:
        failures.append(f"machine.nproc missing or < 1: {machine!r}")
    if "cpu_model" not in machine:
        failures.append("machine.cpu_model absent")
    if not isinstance(machine.get("yardstick_epsilon_qhull_us_4c"), (int, float)):
        failures.append("machine.yardstick_epsilon_qhull_us_4c absent")
    for mode in ("seeds_on", "seeds_off"):
        block = report.get("user_success", {}).get(mode, {})
        low, high = (block.get("success_wilson95") or [None, None])
        rate = block.get("success_rate")
        if not all(isinstance(v, (int, float)) for v in (low, high, rate)) or not low <= rate <= high:
            failures.append(f"user_success.{mode}: rate/interval missing or inconsistent: {block!r}")
        if block.get("runs", 0) < 1 or block.get("solutions_invalid", -1) < 0:
            failures.append(f"user_success.{mode}: no runs or no validity count")
    if "medians" not in report:
        failures.append("medians absent")
    if failures:
        print(run.stdout)
        sys.exit("bench JSON: " + "; ".join(failures))
    print("bench JSON ok:", {key: report[key] for key in FIGURES}, "missing:", missing)


if __name__ == "__main__":
    main()

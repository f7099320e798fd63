#!/usr/bin/env python3
"""Runs `grasp-tool bench --json --quick` and checks its JSON: it parses, has
every figure key, each figure is a positive number or null and then named in
"missing", the stage-1 convergence figures say how many runs reached a
negative energy, every stage-1 mesh counts legal and rejected placements
that add up, the fast and Qhull epsilons agree, and the machine block names
the core count."""
import json
import subprocess
import sys

STAGE1_MESHES = ["cylinder", "sphere_mesh", "mug", "airplane", "bowl"]
FIGURES = [
    "epsilon_fast_us_4c",
    "epsilon_qhull_us_4c",
    "epsilon_speedup_vs_qhull",
    "epsilon_volume_fast_us_4c",
    "epsilon_volume_speedup_vs_qhull",
    "epsilon_qhull_fastest_us_4c",
    "epsilon_speedup_vs_qhull_fastest",
    "stage1_evals_per_s",
    "stage1_evals_per_s_mesh",
] + [f"stage1_evals_per_cpu_s_{mesh}" for mesh in STAGE1_MESHES] + [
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
ALWAYS_MEASURED = FIGURES[:9 + len(STAGE1_MESHES)]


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
    meshes = {row.get("mesh"): row for row in report.get("stage1_meshes", [])}
    for mesh in STAGE1_MESHES:
        row = meshes.get(mesh)
        if row is None:
            failures.append(f"stage1_meshes has no {mesh}")
            continue
        counts = [row.get(k) for k in ("evaluations", "legal", "rejected")]
        if not all(isinstance(v, int) and v >= 0 for v in counts) or counts[0] < 1:
            failures.append(f"stage1_meshes.{mesh}: evaluations/legal/rejected missing: {row!r}")
        elif counts[1] + counts[2] != counts[0]:
            failures.append(f"stage1_meshes.{mesh}: legal + rejected != evaluations: {row!r}")
        if row.get("approaches", 0) < 2:
            failures.append(f"stage1_meshes.{mesh}: fewer than 2 approaches")
    details = report.get("epsilon_details", {})
    for key in ("epsilon_max_relative_difference", "volume_max_relative_difference"):
        value = details.get(key)
        if not isinstance(value, (int, float)) or not value < 1e-6:
            failures.append(f"epsilon_details.{key}: fast and Qhull disagree: {value!r}")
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

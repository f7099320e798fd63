#!/usr/bin/env python3
"""Imperfect wrist input over many seeds: each models/scenarios/input_*.yaml
(and the clean default) run by handsim for seeds 1..N, with the wrist filter
on and, for comparison, off. Prints per scenario: runs that closed, runs whose
executed grasp held (Wilson 95 % intervals), the median time to "close", and
the most pre-shape target changes in any second (median and max over runs).

  usage: tests/scenario/input_sweep.py [BUILD_DIR] [SEEDS]   (default build, 10)
"""
import os
import statistics
import sys
import tempfile

from sweep_support import ROOT, run, wilson

SCENARIOS = ["input_noise", "input_dropouts", "input_drift", "input_arm_lag"]


def scenario_file(name, folder, filter_on):
    source = os.path.join(ROOT, "models", "scenarios", name + ".yaml")
    if filter_on:
        return source
    # The same scenario with the controller's wrist filter off.
    with open(source, encoding="utf-8") as f:
        text = f.read()
    path = os.path.join(folder, name + "_unfiltered.yaml")
    with open(path, "w", encoding="utf-8") as f:
        f.write(text + "controller: {tracker: {filter: {enabled: false}}}\n")
    return path


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build")
    seeds = int(sys.argv[2]) if len(sys.argv) > 2 else 10
    handsim = os.path.join(build, "bin", "handsim")
    print(f"{'scenario':<16} {'filter':<6} {'closed':>10} {'held':>10}  held 95% CI   "
          f"close s (median)  changes/s median max")
    with tempfile.TemporaryDirectory() as folder:
        for name in SCENARIOS:
            for filter_on in (True, False):
                path = scenario_file(name, folder, filter_on)
                closed = held = 0
                close_s = []
                changes = []
                for seed in range(1, seeds + 1):
                    report = run(handsim, path, seed, os.path.join(folder, "report.json"))
                    if report.get("time_to_close_s") is not None:
                        closed += 1
                        close_s.append(report["time_to_close_s"])
                    held += 1 if report.get("grasp_held") else 0
                    changes.append(report["preshape_target"]["max_changes_per_s"])
                low, high = wilson(held, seeds)
                median_close = f"{statistics.median(close_s):.2f}" if close_s else "-"
                print(f"{name:<16} {'on' if filter_on else 'off':<6} {closed:>4}/{seeds:<5} "
                      f"{held:>4}/{seeds:<5} [{low:.2f}, {high:.2f}]   {median_close:>8}"
                      f"          {statistics.median(changes):>4} {max(changes):>4}", flush=True)


if __name__ == "__main__":
    main()

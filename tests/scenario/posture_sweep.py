#!/usr/bin/env python3
"""The posture channel over many seeds (issue 16 §1): models/scenarios/
posture_power.yaml and posture_pinch.yaml (the same approach, the user asking
for the power grasp or the pinch on a noisy channel), and the same approach
without the channel, each run by handsim for seeds 1..N. Prints per case the
runs whose executed grasp held (Wilson 95 % intervals), the executed grasp's
eigengrasp-0 amplitude (the Barrett's spread - 1.13 rad: median and range),
the most pre-shape target changes in a second, and over all channel runs the
correlation between the requested amplitude and the executed one.

  usage: tests/scenario/posture_sweep.py [BUILD_DIR] [SEEDS]   (default build, 10)
"""
import os
import statistics
import sys
import tempfile

from sweep_support import ROOT, run, wilson


def without_channel(folder):
    source = os.path.join(ROOT, "models", "scenarios", "posture_power.yaml")
    with open(source, encoding="utf-8") as f:
        lines = f.read().splitlines()
    kept, skipping = [], False
    for line in lines:
        if line.startswith("posture_channel:"):
            skipping = True
            continue
        if skipping and line.startswith("  "):
            continue
        skipping = False
        kept.append(line.replace("posture-power", "posture-none"))
    path = os.path.join(folder, "posture_none.yaml")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(kept) + "\n")
    return path


def correlation(xs, ys):
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    sxx = sum((x - mx) ** 2 for x in xs)
    syy = sum((y - my) ** 2 for y in ys)
    return sxy / (sxx * syy) ** 0.5 if sxx > 0 and syy > 0 else float("nan")


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build")
    seeds = int(sys.argv[2]) if len(sys.argv) > 2 else 10
    handsim = os.path.join(build, "bin", "handsim")
    requested, executed = [], []
    print(f"{'case':<8} {'held':>8}  held 95% CI   e0 executed median [min, max]   changes/s max")
    with tempfile.TemporaryDirectory() as folder:
        cases = [("power", os.path.join(ROOT, "models", "scenarios", "posture_power.yaml")),
                 ("pinch", os.path.join(ROOT, "models", "scenarios", "posture_pinch.yaml")),
                 ("none", without_channel(folder))]
        for name, path in cases:
            held, amplitudes, changes = 0, [], []
            for seed in range(1, seeds + 1):
                report = run(handsim, path, seed, os.path.join(folder, "report.json"))
                held += 1 if report["grasp_held"] else 0
                changes.append(report["preshape_target"]["max_changes_per_s"])
                at_close = report.get("posture_at_close")
                if at_close:
                    amplitudes.append(at_close["grasp_amplitudes"][0])
                    if at_close["wished_amplitudes"][0] is not None:
                        requested.append(at_close["wished_amplitudes"][0])
                        executed.append(at_close["grasp_amplitudes"][0])
            low, high = wilson(held, seeds)
            spread = (f"{statistics.median(amplitudes):6.2f} [{min(amplitudes):5.2f}, "
                      f"{max(amplitudes):5.2f}]") if amplitudes else "      -        "
            print(f"{name:<8} {held:>3}/{seeds:<4} [{low:.2f}, {high:.2f}]   {spread}"
                  f"             {max(changes)}")
    print(f"correlation of requested and executed e0 over {len(executed)} runs: "
          f"{correlation(requested, executed):.2f}")


if __name__ == "__main__":
    main()

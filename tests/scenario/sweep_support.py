"""What the handsim sweeps share (input_sweep.py, posture_sweep.py): the
source tree, a Wilson 95 % interval and one lockstep run's JSON report."""
import json
import math
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def wilson(successes, n, z=1.96):
    if n == 0:
        return (0.0, 0.0)
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (max(0.0, centre - half), min(1.0, centre + half))


def run(handsim, scenario_path, seed, report_path):
    subprocess.run([handsim, "run", scenario_path, "--seed", str(seed), "--quiet", "--report",
                    report_path], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    with open(report_path, encoding="utf-8") as f:
        return json.load(f)

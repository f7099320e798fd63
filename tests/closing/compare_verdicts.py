#!/usr/bin/env python3
"""Compares two closing_verdicts dumps of the same candidate set.

usage: compare_verdicts.py BEFORE.txt AFTER.txt

Prints how many closings changed status, force closure or acceptance, the
epsilon and DOF differences of the rest, and each changed line.
"""
import sys


def read(path):
    rows = {}
    with open(path, encoding="utf-8") as handle:
        for line in handle:
            fields = line.split()
            key = tuple(fields[:3])
            rows[key] = {
                "status": int(fields[3]),
                "steps": int(fields[4]),
                "palm": int(fields[5]),
                "fc": int(fields[6]),
                "accepted": int(fields[7]),
                "epsilon": float(fields[8]),
                "dofs": [float(x) for x in fields[9:]],
            }
    return rows


def main():
    before, after = read(sys.argv[1]), read(sys.argv[2])
    if before.keys() != after.keys():
        sys.exit("the two dumps are of different candidate sets")
    changed = {"status": 0, "palm": 0, "fc": 0, "accepted": 0}
    max_dof = 0.0
    max_eps = 0.0
    steps_before = steps_after = 0
    for key in before:
        b, a = before[key], after[key]
        steps_before += b["steps"]
        steps_after += a["steps"]
        differs = [name for name in changed if b[name] != a[name]]
        for name in differs:
            changed[name] += 1
        if differs:
            print("changed", " ".join(key), differs,
                  f"eps {b['epsilon']:.4f} -> {a['epsilon']:.4f}",
                  "dof diff %.4f" % max(abs(x - y) for x, y in zip(b["dofs"], a["dofs"])))
            continue
        max_dof = max(max_dof, max(abs(x - y) for x, y in zip(b["dofs"], a["dofs"])))
        max_eps = max(max_eps, abs(b["epsilon"] - a["epsilon"]))
    n = len(before)
    print(f"{n} closings; changed: " + ", ".join(f"{k} {v}" for k, v in changed.items()))
    print(f"unchanged verdicts: max DOF difference {max_dof:.5f} rad, max epsilon difference {max_eps:.5f}")
    print(f"steps per closing {steps_before / n:.1f} -> {steps_after / n:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Checks `grasp-tool plan --deterministic --json` (issue 15, item 4):

1. two runs with the same arguments print the same bytes;
2. every solution carries every URDF movable joint's value by name and each
   DOF's breakaway state, and the link poses rebuilt from those joint values
   by forward kinematics over the URDF (read here with the standard library,
   independently of the planner's hand model) match the link poses in the
   JSON.

usage: check_plan_json.py GRASP_TOOL HAND URDF OBJECT APPROACH_FROM [--lift-test]
"""
import json
import math
import subprocess
import sys
import xml.etree.ElementTree as ElementTree


def matmul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(4)) for c in range(4)] for r in range(4)]


def translation(x, y, z):
    return [[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]]


def rotation(axis, angle):
    """Rodrigues: a 4x4 rotation by angle about the unit axis."""
    x, y, z = axis
    c, s, t = math.cos(angle), math.sin(angle), 1 - math.cos(angle)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y, 0],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x, 0],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c, 0],
            [0, 0, 0, 1]]


def origin(element):
    """URDF <origin xyz rpy>: translation, then fixed-axis roll, pitch, yaw."""
    if element is None:
        return translation(0, 0, 0)
    xyz = [float(v) for v in element.get("xyz", "0 0 0").split()]
    roll, pitch, yaw = [float(v) for v in element.get("rpy", "0 0 0").split()]
    rpy = matmul(rotation((0, 0, 1), yaw), matmul(rotation((0, 1, 0), pitch),
                                                  rotation((1, 0, 0), roll)))
    return matmul(translation(*xyz), rpy)


def forward_kinematics(urdf_path, joint_values, X_object_hand):
    robot = ElementTree.parse(urdf_path).getroot()
    children = {}
    child_links = set()
    movable = []
    for joint in robot.findall("joint"):
        parent = joint.find("parent").get("link")
        child = joint.find("child").get("link")
        children.setdefault(parent, []).append(joint)
        child_links.add(child)
        if joint.get("type") != "fixed":
            movable.append(joint.get("name"))
    roots = [link.get("name") for link in robot.findall("link")
             if link.get("name") not in child_links]
    assert len(roots) == 1, roots
    poses = {roots[0]: X_object_hand}
    queue = [roots[0]]
    while queue:
        parent = queue.pop(0)
        for joint in children.get(parent, []):
            pose = matmul(poses[parent], origin(joint.find("origin")))
            kind = joint.get("type")
            if kind != "fixed":
                axis_element = joint.find("axis")
                axis = [float(v) for v in (axis_element.get("xyz") if axis_element is not None
                                           else "1 0 0").split()]
                norm = math.sqrt(sum(v * v for v in axis))
                axis = [v / norm for v in axis]
                q = joint_values[joint.get("name")]
                if kind == "prismatic":
                    motion = translation(*[v * q for v in axis])
                else:
                    motion = rotation(axis, q)
                pose = matmul(pose, motion)
            child = joint.find("child").get("link")
            poses[child] = pose
            queue.append(child)
    return poses, movable


def row_major(values):
    return [values[0:4], values[4:8], values[8:12], values[12:16]]


def fail(message):
    print("check_plan_json: " + message, file=sys.stderr)
    sys.exit(1)


def main():
    tool, hand, urdf, object_name, approach = sys.argv[1:6]
    extra = sys.argv[6:]
    command = [tool, "plan", "--hand", hand, "--object", object_name, "--approach-from", approach,
               "--deterministic", "--json"] + extra
    runs = [subprocess.run(command, capture_output=True, timeout=600) for _ in range(2)]
    for run in runs:
        if run.returncode != 0:
            fail("%s exited %d: %s" % (" ".join(command), run.returncode, run.stderr.decode()))
    if runs[0].stdout != runs[1].stdout:
        first, second = runs[0].stdout.decode().splitlines(), runs[1].stdout.decode().splitlines()
        differing = [i for i in range(min(len(first), len(second))) if first[i] != second[i]]
        fail("two runs differ (%d vs %d lines; first differing line %s)" %
             (len(first), len(second), differing[:1]))
    report = json.loads(runs[0].stdout)
    solutions = report["solutions"]
    if not solutions:
        fail("no solution to check")
    worst = 0.0
    for rank, solution in enumerate(solutions):
        joints = solution["joints_rad"]
        X_object_hand = row_major(solution["X_ObjectHand"])
        poses, movable = forward_kinematics(urdf, joints, X_object_hand)
        missing = sorted(set(movable) - set(joints))
        if missing:
            fail("solution %d lacks joints %s" % (rank, missing))
        if len(solution["dof_states"]) != len(solution["dofs"]):
            fail("solution %d: %d DOF states for %d DOFs" %
                 (rank, len(solution["dof_states"]), len(solution["dofs"])))
        for name, state in solution["dof_states"].items():
            if state["broken_away"] != (state["breakaway_at_rad"] is not None):
                fail("solution %d: DOF %s breakaway state is inconsistent" % (rank, name))
        for link, values in solution["X_ObjectLink"].items():
            expected = row_major(values)
            rebuilt = poses[link]
            error = max(abs(rebuilt[r][c] - expected[r][c]) for r in range(3) for c in range(4))
            worst = max(worst, error)
            if error > 1e-9:
                fail("solution %d, link %s: rebuilt pose differs by %g" % (rank, link, error))
    broken = sum(state["broken_away"] for s in solutions for state in s["dof_states"].values())
    print("check_plan_json: %s on %s: %d bytes identical twice, %d solutions, %d links each "
          "rebuilt within %.1e, %d DOFs broken away" %
          (hand, object_name, len(runs[0].stdout), len(solutions),
           len(solutions[0]["X_ObjectLink"]), worst, broken))


if __name__ == "__main__":
    main()

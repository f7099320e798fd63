#!/usr/bin/env python3
"""Host-side checks of the HIL guest's results (tests/hil/run-hil.sh).

Reads the console log (sections between @@HIL-BEGIN/@@HIL-END markers), the
guest's /log folder (candump -L logs, handctl's report, the emulator's output
and its scripted user's report) and the HIL configuration handctl ran with
(its safety envelope: joint limits, step, speed and acceleration per DOF, and
the RT rate), prints one line per check and exits 1 if any fails. Every
check is about behaviour seen on the kernel's vcan0, in the firmware's own
output, or in the emulator's physics.
usage: check_hil.py CONSOLE_LOG LOG_DIR HIL_YAML
"""
import json
import math
import re
import sys
from pathlib import Path

# Barrett IDs (devices.md §A): host->puck uses the node number, host->group
# 0x400|g, puck replies 0x400|(node<<5)|group.
HAND_NODES = (11, 12, 13, 14)
NODE_NAMES = {11: "F1", 12: "F2", 13: "F3", 14: "spread"}
GROUP_FLAG = 0x400
HAND_GROUP = 0x405
POSITION_REPLY_GROUP = 3
PROPERTY_REPLY_GROUP = 6
PROP_STAT, PROP_MODE, PROP_CMD, PROP_P = 5, 8, 29, 48
CMD_HI, CMD_CLOSE = 13, 18
MODE_IDLE, MODE_PID = 0, 3
FINGER_NODES = (11, 12, 13)
SPREAD_NODE = 14
# devices.md "Conversions": 4096 counts per motor revolution through 125:1
# (finger inner link) and 17.5:1 (spread).
COUNTS_PER_RAD = {
    node: 4096 * (17.5 if node == SPREAD_NODE else 125.0) / (2 * math.pi) for node in HAND_NODES
}
# The hand's DOF order in handctl.yaml (hand.dofs) and the puck of each.
DOF_NODES = {"spread": 14, "f1": 11, "f2": 12, "f3": 13}
# The safety envelope's keys of each hand.dofs entry the checks use.
LIMIT_KEYS = {"min_rad", "max_rad", "max_velocity_rad_s", "max_acceleration_rad_s2", "max_step_rad"}
# Setpoints are whole motor counts (rounded): a step may be off by 1 count,
# a change of step by 2.
STEP_ROUNDING_COUNTS = 1
STEP_CHANGE_ROUNDING_COUNTS = 2
# The acceleration check compares single-cycle steps this many cycles apart
# (as well as adjacent ones): the bound grows with the distance, the
# rounding does not, so a sustained excess cannot hide in the rounding.
ACCELERATION_WINDOW_CYCLES = 10
# Motor-count ranges: fingers 0..140 deg of the inner link, spread 0..180 deg.
COUNT_RANGE = {11: (0, 199111), 12: (0, 199111), 13: (0, 199111), 14: (0, 35840)}
RT_RATE_HZ = 500.0  # firmware/config/handctl.yaml rt.rate_hz
# The user's "close" (a uinput key press) to CMD=CLOSE on the bus: evdev is
# polled every RT cycle (2 ms); the rest is guest scheduling.
CLOSE_LATENCY_BOUND_S = 0.100
# A finger that stopped on the object: its motor moves less than this over
# the second before the fault (0.2 deg of the inner link).
HOLD_STILL_RAD = 0.0035
# HandLink's reply deadline (10 ms) plus two RT cycles (the first unanswered
# request, the cycle that sees it overdue: 4 ms), plus 6 ms for guest
# scheduling (guest time is instruction-counted, so host load cannot add to it).
WATCHDOG_BOUND_S = 0.020

failures = []


def check(ok, what):
    print(("  ok   " if ok else "  FAIL ") + what)
    if not ok:
        failures.append(what)
    return ok


def sections(console_text):
    """name -> (text, rc); also prints each section's guest time."""
    found = {}
    pattern = re.compile(
        r"@@HIL-BEGIN (\S+) at=([\d.]+)\r?\n(.*?)@@HIL-END \1 rc=(\d+) at=([\d.]+)", re.S
    )
    for match in pattern.finditer(console_text):
        found[match.group(1)] = (match.group(3), int(match.group(4)))
        began, ended = float(match.group(2)), float(match.group(5))
        print(f"  {match.group(1)}: guest t={began:.1f}..{ended:.1f} s, rc={match.group(4)}")
    return found


class Frame:
    def __init__(self, time_s, can_id, data):
        self.time_s, self.can_id, self.data = time_s, can_id, data

    def set_of(self):
        """(property, value) if this is a SET (4 or 6 bytes, bit 7 of byte 0)."""
        if len(self.data) not in (4, 6) or not self.data[0] & 0x80 or self.data[1] != 0:
            return None
        value = int.from_bytes(bytes(self.data[2:]), "little", signed=True)
        return self.data[0] & 0x7F, value

    def from_node(self):
        return (self.can_id >> 5) & 0x1F if self.can_id & GROUP_FLAG else 0


def read_can_log(path):
    frames = []
    line_pattern = re.compile(r"^\((\d+\.\d+)\) vcan0 ([0-9A-F]{3})#([0-9A-F]*)$")
    for line in path.read_text().splitlines():
        match = line_pattern.match(line.strip())
        if not match:
            check(False, f"{path.name}: unreadable candump line {line!r}")
            continue
        data = bytes.fromhex(match.group(3))
        frames.append(Frame(float(match.group(1)), int(match.group(2), 16), list(data)))
    return frames


def expected_id(can_id):
    """Host frames go to nodes 1..31 (enumeration), the bus or the hand group;
    puck frames come from a hand puck to the position or property group."""
    if not can_id & GROUP_FLAG:
        return 1 <= can_id <= 31
    node, group = (can_id >> 5) & 0x1F, can_id & 0x1F
    if node == 0:
        return group in (0, 5)
    return node in HAND_NODES and group in (POSITION_REPLY_GROUP, PROPERTY_REPLY_GROUP)


def position_commands(frames):
    """SET P frames from the host to one hand puck: (frame, node, counts)."""
    found = []
    for frame in frames:
        written = frame.set_of()
        if written and written[0] == PROP_P and frame.can_id in HAND_NODES:
            found.append((frame, frame.can_id, written[1]))
    return found


def is_hand_stop(frame):
    return frame.can_id == HAND_GROUP and frame.set_of() == (PROP_MODE, MODE_IDLE)


def check_bring_up(name, frames):
    unexpected = sorted({f"0x{f.can_id:03X}" for f in frames if not expected_id(f.can_id)})
    check(not unexpected, f"{name}: {len(frames)} frames, none from unexpected IDs {unexpected}")
    for node in HAND_NODES:
        woke = any(
            f.set_of() == (PROP_STAT, 2) and f.can_id in (node, GROUP_FLAG) for f in frames
        )
        check(woke, f"{name}: wake-up STAT=2 written to {NODE_NAMES[node]} (node {node})")
        answered = any(f.from_node() == node for f in frames)
        check(answered, f"{name}: {NODE_NAMES[node]} (node {node}) answered")


def check_hi(name, frames):
    hi_times = {}
    for frame in frames:
        if frame.set_of() == (PROP_CMD, CMD_HI) and frame.can_id in HAND_NODES:
            hi_times.setdefault(frame.can_id, frame.time_s)
    check(
        sorted(hi_times) == list(HAND_NODES),
        f"{name}: HI (CMD=13) sent to nodes {sorted(hi_times)}",
    )
    if len(hi_times) == 4:
        check(
            max(hi_times[n] for n in (11, 12, 13)) < hi_times[14],
            f"{name}: HI to the fingers before the spread",
        )


def check_position_stream(name, frames, start_s, end_s):
    commands = [c for c in position_commands(frames) if start_s <= c[0].time_s <= end_s]
    nodes = sorted({node for _, node, _ in commands})
    check(nodes == list(HAND_NODES), f"{name}: position commands (SET P) to nodes {nodes}")
    out_of_range = [
        (node, counts)
        for _, node, counts in commands
        if not COUNT_RANGE[node][0] <= counts <= COUNT_RANGE[node][1]
    ]
    check(
        not out_of_range,
        f"{name}: all {len(commands)} position commands within the joint ranges"
        + (f" (first outside: {out_of_range[0]})" if out_of_range else ""),
    )
    return commands


def read_dof_limits(config_path):
    """The safety envelope of the HIL configuration: hand.dofs as name ->
    {min_rad, max_rad, max_velocity_rad_s, max_acceleration_rad_s2,
    max_step_rad}, and rt.rate_hz. A small reader of the shipped file's own
    layout (the host has no YAML module to rely on); a key it cannot find is
    a failed check."""
    limits, current, section, in_dofs, rate_hz = {}, None, None, False, None
    for line in config_path.read_text().splitlines():
        text = line.split("#", 1)[0].rstrip()
        if not text:
            continue
        if not text.startswith(" "):
            section, in_dofs = text.rstrip(":"), False
            continue
        rate = re.match(r"^  rate_hz: (\S+)$", text)
        if section == "rt" and rate:
            rate_hz = float(rate.group(1))
        if section != "hand":
            continue
        if not text.startswith("    "):
            in_dofs = text == "  dofs:"
            continue
        name = re.match(r"^    - name: (\S+)$", text)
        if in_dofs and name:
            current = limits.setdefault(name.group(1), {})
            continue
        value = re.match(r"^      (\w+): (\S+)$", text)
        if in_dofs and current is not None and value and value.group(1) in LIMIT_KEYS:
            current[value.group(1)] = float(value.group(2))
    for dof in DOF_NODES:
        check(
            set(limits.get(dof, {})) == LIMIT_KEYS,
            f"{config_path.name}: hand.dofs {dof} limits {limits.get(dof)}",
        )
    check(rate_hz is not None and rate_hz > 0, f"{config_path.name}: rt.rate_hz {rate_hz}")
    return limits, rate_hz


def packed_positions(frames):
    """Position replies (group 3) of the hand pucks: (time, node, motor counts)."""
    found = []
    for frame in frames:
        node = frame.from_node()
        if node in HAND_NODES and frame.can_id & 0x1F == POSITION_REPLY_GROUP and len(frame.data) >= 3:
            counts = ((frame.data[0] & 0x3F) << 16) | (frame.data[1] << 8) | frame.data[2]
            if counts & (1 << 21):
                counts -= 1 << 22
            found.append((frame.time_s, node, counts))
    return found


def setpoints_by_cycle(frames, start_s, end_s):
    """SET P to each hand puck between start_s and end_s: node -> [(cycle,
    counts)]. Cycles are numbered by the GET P to the hand (0x405) the
    firmware sends once per RT cycle, after that cycle's setpoints: counting
    them, not reading candump's stamps, gives exact steps even when a
    cycle's frames reach candump late. Two setpoints of one puck under one
    number (a lost request) are one cycle apart, and so are the rest."""
    cycle, by_node = 0, {node: [] for node in HAND_NODES}
    for frame in frames:
        if frame.can_id == HAND_GROUP and frame.data == [PROP_P]:
            cycle += 1
            continue
        written = frame.set_of()
        if start_s <= frame.time_s < end_s and written and written[0] == PROP_P and frame.can_id in HAND_NODES:
            by_node[frame.can_id].append((cycle, written[1]))
    for node, stream in by_node.items():
        offset, fixed = 0, []
        for number, counts in stream:
            number += offset
            if fixed and number <= fixed[-1][0]:
                offset += fixed[-1][0] + 1 - number
                number = fixed[-1][0] + 1
            fixed.append((number, counts))
        by_node[node] = fixed
    return by_node


def check_preshape(frames, limits, rate_hz, armed_s, close_s):
    """SET P between arming and the user's close: the pre-shape, within the
    configuration's safety envelope (firmware/safety_envelope.hpp: joint
    limits, per-cycle step, speed and change of speed per cycle)."""
    by_node = setpoints_by_cycle(frames, armed_s, close_s)
    count = sum(len(stream) for stream in by_node.values())
    period_s = 1.0 / rate_hz
    moved = {}
    for dof, node in DOF_NODES.items():
        values = [counts for _, counts in by_node[node]]
        moved[dof] = (max(values) - min(values)) / COUNTS_PER_RAD[node] if values else 0.0
    check(
        max(moved[f"f{i}"] for i in (1, 2, 3)) >= 0.1,
        "pre-shape: finger setpoints change before the close (range "
        + ", ".join(f"{dof} {rad:.2f}" for dof, rad in moved.items())
        + " rad)",
    )
    outside = []
    for dof, node in DOF_NODES.items():
        low = limits[dof]["min_rad"] * COUNTS_PER_RAD[node] - 1
        high = limits[dof]["max_rad"] * COUNTS_PER_RAD[node] + 1
        outside += [(dof, counts) for _, counts in by_node[node] if not low <= counts <= high]
    check(
        count > 0 and not outside,
        f"pre-shape: all {count} setpoints within the configured joint limits"
        + (f" (first outside: {outside[0]})" if outside else ""),
    )

    # Steps: (dof, cycle, counts moved, cycles taken) of each pair of setpoints.
    steps = {dof: [] for dof in DOF_NODES}
    for dof, node in DOF_NODES.items():
        stream = by_node[node]
        for (k0, c0), (k1, c1) in zip(stream, stream[1:]):
            steps[dof].append((k1, c1 - c0, k1 - k0))

    def check_step_bound(what, key, per_cycle_rad, unit, scale):
        worst, beyond = {}, []
        for dof, node in DOF_NODES.items():
            allowed = per_cycle_rad(limits[dof]) * COUNTS_PER_RAD[node]
            worst[dof] = 0.0
            for cycle, moved_counts, cycles in steps[dof]:
                worst[dof] = max(worst[dof], abs(moved_counts) / COUNTS_PER_RAD[node] / cycles * scale)
                if abs(moved_counts) > allowed * cycles + STEP_ROUNDING_COUNTS:
                    beyond.append((dof, cycle, moved_counts, cycles))
        check(
            any(steps.values()) and not beyond,
            f"pre-shape: setpoint {what} within {key} (largest "
            + ", ".join(f"{dof} {worst[dof]:.4g}/{limits[dof][key]:g}" for dof in DOF_NODES)
            + f" {unit})"
            + (f"; first beyond: {beyond[0]}" if beyond else ""),
        )

    check_step_bound("steps", "max_step_rad", lambda limit: limit["max_step_rad"], "rad per cycle", 1.0)
    check_step_bound(
        "speed", "max_velocity_rad_s", lambda limit: limit["max_velocity_rad_s"] * period_s, "rad/s", rate_hz
    )

    # The envelope changes the speed by at most max_acceleration * period per
    # cycle, so single-cycle steps n cycles apart differ by at most
    # n * max_acceleration * period^2.
    worst, beyond, pairs = {}, [], 0
    for dof, node in DOF_NODES.items():
        per_cycle = {cycle: moved_counts for cycle, moved_counts, cycles in steps[dof] if cycles == 1}
        worst[dof] = 0.0
        for cycle, later in per_cycle.items():
            for apart in (1, ACCELERATION_WINDOW_CYCLES):
                earlier = per_cycle.get(cycle - apart)
                if earlier is None:
                    continue
                pairs += 1
                change = abs(later - earlier)
                allowed = apart * limits[dof]["max_acceleration_rad_s2"] * period_s**2 * COUNTS_PER_RAD[node]
                if change > allowed + STEP_CHANGE_ROUNDING_COUNTS:
                    beyond.append((dof, cycle, apart, change))
                if apart == ACCELERATION_WINDOW_CYCLES:
                    worst[dof] = max(worst[dof], change / COUNTS_PER_RAD[node] / (apart * period_s**2))
    check(
        pairs > 0 and not beyond,
        f"pre-shape: setpoint speed changes within max_acceleration_rad_s2 over 1 and "
        f"{ACCELERATION_WINDOW_CYCLES} cycles, {pairs} step pairs (largest over "
        f"{ACCELERATION_WINDOW_CYCLES} cycles "
        + ", ".join(f"{dof} {worst[dof]:.1f}/{limits[dof]['max_acceleration_rad_s2']:g}" for dof in DOF_NODES)
        + " rad/s^2)"
        + (f"; first beyond (dof, cycle, cycles apart, counts): {beyond[0]}" if beyond else ""),
    )


def check_close_and_hold(frames, close_s, silent_s):
    """The user's close on the bus (CMD=CLOSE to the fingers), then the hold
    (MODE=PID to the hand) with the fingers still on the object."""
    closes = {}
    for frame in frames:
        if frame.time_s >= close_s and frame.set_of() == (PROP_CMD, CMD_CLOSE):
            closes.setdefault(frame.can_id, frame.time_s)
    if check(
        sorted(closes) == list(FINGER_NODES),
        f"close: CMD=CLOSE to fingers {sorted(closes)} after the user's press",
    ):
        latency = max(closes.values()) - close_s
        check(
            latency <= CLOSE_LATENCY_BOUND_S,
            f"close: on the bus {1e3 * latency:.1f} ms after the key press "
            f"(bound {1e3 * CLOSE_LATENCY_BOUND_S:.0f} ms)",
        )
    holds = [
        f.time_s
        for f in frames
        if close_s <= f.time_s < silent_s
        and f.can_id == HAND_GROUP
        and f.set_of() == (PROP_MODE, MODE_PID)
    ]
    if not check(bool(holds), "hold: MODE=PID to the hand (0x405) after the close"):
        return
    hold_s = holds[0]
    check(hold_s < silent_s - 1.0, f"hold: {silent_s - hold_s:.1f} s before the fault")
    reported = packed_positions(f for f in frames if silent_s - 1.0 <= f.time_s < silent_s)
    spans = {}
    for node in FINGER_NODES:
        counts = [c for _, n, c in reported if n == node]
        spans[node] = (min(counts), max(counts)) if counts else None
    check(
        all(span is not None for span in spans.values())
        and all((hi - lo) / COUNTS_PER_RAD[n] <= HOLD_STILL_RAD for n, (lo, hi) in spans.items()),
        "hold: fingers still over the second before the fault (motor at "
        + ", ".join(
            f"{NODE_NAMES[n]} {span[1] / COUNTS_PER_RAD[n]:.2f} rad" if span else f"{NODE_NAMES[n]} -"
            for n, span in spans.items()
        )
        + ")",
    )


def check_user(log_dir):
    """The emulator's scripted user: what it saw and did, and the lift test of
    the grasp as the emulator's physics left it. Returns its report."""
    user = json.loads((log_dir / "run.user.json").read_text())
    at = lambda key: (user.get(key) or {}).get("unix_s")
    check(user["controller_armed_at"] is not None, "user: saw handctl arm (its log)")
    check(at("first_preshape_at") is not None, "user: saw the pre-shape (handctl's preshape state)")
    check(
        at("first_close_at") is not None and user["close_presses"] >= 1,
        f"user: pressed close {user['close_presses']} time(s), "
        f"{user.get('grasp_position_error_m', float('nan')) * 1e3:.2f} mm from the planned grasp",
    )
    check(at("holding_at") is not None, "user: saw the hand holding")
    check(at("lifted_at") is not None, f"user: lifted (phase {user['user_phase']})")
    lift = user.get("lift_test") or {}
    check(
        user["grasp_held"] is True,
        f"grasp held per the emulator's physics: lift test held={lift.get('held')}, "
        f"displacement {1e3 * lift.get('max_displacement_m', float('nan')):.1f} mm, "
        f"rotation {math.degrees(lift.get('max_rotation_rad', float('nan'))):.1f} deg, "
        f"controller holding at the lift={user.get('controller_holding_at_lift')}",
    )
    check(user["malformed_log_records"] == 0, "user: every handctl log record it read parsed")
    return user


def failures_in_limits(limits, rate_hz):
    return rate_hz is None or any(set(limits.get(dof, {})) != LIMIT_KEYS for dof in DOF_NODES)


def check_html_report(log_dir, report):
    """handctl run --html: the page holds the run as the controller saw it
    (the data the page reads, not the page drawn: the browser tests draw
    handsim's page, the same code), and its summary is handctl's JSON report."""
    path = log_dir / "run.html"
    if not check(path.exists(), "handctl wrote the HTML report (--html)"):
        return
    page = path.read_text()
    found = re.search(r'<script id="session-data" type="application/json">(.*?)</script>', page, re.S)
    if not check(bool(found), f"the HTML report ({len(page) / 1e6:.2f} MB) holds its data"):
        return
    data = json.loads(found.group(1))
    session = data["session"]
    check(
        data["kind"] == "session" and session["program"] == "handctl",
        f"a handctl session report: kind {data['kind']}, program {session['program']}, mode {session['mode']}",
    )
    check(data["summary"]["report"] == report, "its summary is the JSON report handctl wrote")
    t, states = data["replay"]["t"], data["replay"]["state"]
    duration = report["duration_s"]
    # A frame every 20 ms from the first with a tracker pose and motor
    # feedback (handctl records a run as one of unknown length).
    check(
        0.9 * duration / 0.02 <= len(t) <= duration / 0.02 + 2 and len(t) == len(states)
        and t[-1] - t[0] >= 0.9 * duration,
        f"{len(t)} frames over {t[-1] - t[0]:.1f} s of the {duration:.1f} s armed",
    )
    names = [data["states"][s] for s in states]
    shown = [name for i, name in enumerate(names) if i == 0 or names[i - 1] != name]
    expected = ["approach", "preshape", "closing", "holding", "fault"]
    firsts = sorted(expected, key=lambda s: shown.index(s) if s in shown else len(shown))
    check(
        all(s in shown for s in expected) and firsts == expected,
        f"the timeline shows approach, pre-shape, closing, holding and the fault, in that order: {shown[:12]}",
    )
    measured = data["plots"]["dofs_measured_rad"]
    setpoints = data["plots"]["dofs_setpoint_rad"]
    moved = [max(v for v in dof if v is not None) - min(v for v in dof if v is not None) for dof in measured]
    check(max(moved) > 0.3, f"the measured DOFs moved (range {', '.join(f'{m:.2f}' for m in moved)} rad)")
    sent = sum(1 for dof in setpoints for v in dof if v is not None)
    on_its_own = [i for i, name in enumerate(names) if name in ("closing", "holding", "fault")]
    check(
        sent > 0 and all(dof[i] is None for dof in setpoints for i in on_its_own),
        f"{sent} position setpoints recorded, none in the {len(on_its_own)} frames closing, holding or in fault",
    )
    ghosts = sum(1 for g in data["replay"]["ghosts"] if g)
    check(len(data["solutions"]) >= 1 and ghosts > 0, f"{len(data['solutions'])} planner solutions, shown in {ghosts} frames")
    contacts = data.get("grasp", {}).get("contacts") or []
    check(len(contacts) >= 1, f"the executed grasp (first hold): {len(contacts)} contacts as the planner's model sees it")
    wake = data["histograms"]["wake_latency"]
    cycles = report["rt"]["cycles"]
    check(
        0.99 * cycles <= wake["count"] <= cycles + 1,
        f"wake-up latency histogram of {wake['count']} of the {cycles} cycles, p99 {wake['p99_us']:.0f} us",
    )


def check_run(found, log_dir, config_path):
    print(
        "handctl run --best-effort with the scripted user (approach, pre-shape, close, lift;"
        " F1 stops answering 1 s after the lift):"
    )
    text, rc = found.get("run", ("", -1))
    check(rc == 0, f"handctl run exited {rc}")
    check("armed at 500 Hz on vcan0" in text, "handctl armed at 500 Hz on vcan0")
    emulator = (log_dir / "run.emulator").read_text()
    silent = re.search(r"silent from t=\S+ monotonic=(\d+\.\d+) unix=(\d+\.\d+)", emulator)
    if not check(bool(silent), "the emulator silenced puck F1"):
        return
    silent_monotonic_s, silent_s = float(silent.group(1)), float(silent.group(2))
    report = json.loads((log_dir / "run.json").read_text())
    samples = report["tracker"]["samples"]
    check(samples >= 100, f"tracker samples from the pty: {samples}")
    cycles, duration = report["rt"]["cycles"], report["duration_s"]
    check(
        cycles >= 0.9 * RT_RATE_HZ * duration,
        f"RT cycles {cycles} in {duration:.2f} s (>= 90% of 500 Hz), "
        f"overruns {report['rt']['overruns']}",
    )
    # The shipped binary's RT thread, counted by its own interposer
    # (--count-allocations): no heap allocation after arming, through the
    # fault and the latched stop as well (DESIGN.md section 5).
    allocations = report["allocations_after_arm"]
    check(allocations == 0, f"RT-thread heap allocations after arming: {allocations}")
    # handctl's log lines are stamped with CLOCK_MONOTONIC, as is the emulator's.
    faults = re.findall(r"^log (\d+\.\d+) lifecycle_transition armed -> fault reason=(\S+)", text, re.M)
    check(len(faults) == 1, f"one fault transition: {faults}")
    if faults:
        fault_s, reason = float(faults[0][0]), faults[0][1]
        check(
            fault_s >= silent_monotonic_s and reason == "actuator_not_answering",
            f"no fault before the silence; then {reason} "
            f"{1e3 * (fault_s - silent_monotonic_s):.1f} ms after it",
        )
    check(
        report["controller"]["ended_in_fault"]
        and report["controller"]["fault_reason"] == "actuator_not_answering",
        f"fault latched to the end: ended_in_fault={report['controller']['ended_in_fault']} "
        f"reason={report['controller']['fault_reason']!r}",
    )

    check(
        report["controller"]["close_commands"] >= 1,
        f"handctl took {report['controller']['close_commands']} close command(s) from evdev",
    )
    check(
        report["planner"]["stage2_accepted"] >= 1,
        f"planner solutions: {report['planner']['stage2_accepted']} accepted, first after "
        f"{report['planner']['time_to_first_solution_s']} s",
    )

    check_html_report(log_dir, report)

    frames = read_can_log(log_dir / "run.can")
    check_bring_up("CAN log", frames)
    check_hi("CAN log", frames)
    commands = check_position_stream("CAN log", frames, 0.0, float("inf"))
    user = check_user(log_dir)
    limits, rate_hz = read_dof_limits(config_path)
    armed_at, close_at = user.get("controller_armed_at"), user.get("first_close_at")
    if armed_at and close_at and not failures_in_limits(limits, rate_hz):
        check_preshape(frames, limits, rate_hz, armed_at["unix_s"], close_at["unix_s"])
        check_close_and_hold(frames, close_at["unix_s"], silent_s)
    # The firmware asks the hand for its positions every cycle, pre-shaping
    # or holding (the hold sends no setpoints): the stream was alive.
    requests = [
        f for f in frames if f.can_id == HAND_GROUP and f.data == [PROP_P] and silent_s - 1.0 <= f.time_s < silent_s
    ]
    check(
        len(requests) >= 0.9 * RT_RATE_HZ,
        f"{len(requests)} position requests (GET P to 0x405) in the second before the silence "
        f"(>= 90% of 500 Hz)",
    )
    last_f1 = max((f.time_s for f in frames if f.from_node() == 11), default=0.0)
    check(last_f1 <= silent_s, f"F1's last frame {1e3 * (last_f1 - silent_s):+.1f} ms from the silence")
    after = [c for c in commands if c[0].time_s >= silent_s]
    last_motion_s = max((c[0].time_s for c in after), default=silent_s)
    check(
        last_motion_s - silent_s <= WATCHDOG_BOUND_S,
        f"last position command {1e3 * (last_motion_s - silent_s):.1f} ms after the silence "
        f"(bound {1e3 * WATCHDOG_BOUND_S:.0f} ms)",
    )
    stops = [f for f in frames if is_hand_stop(f) and f.time_s >= silent_s]
    if check(bool(stops), "MODE=IDLE to the hand (0x405) after the silence"):
        stop_s = stops[0].time_s
        check(
            stop_s - silent_s <= WATCHDOG_BOUND_S,
            f"stop {1e3 * (stop_s - silent_s):.1f} ms after the silence "
            f"(bound {1e3 * WATCHDOG_BOUND_S:.0f} ms)",
        )
        check(
            not [c for c in commands if c[0].time_s > stop_s],
            "no position command after the stop",
        )


def main():
    if len(sys.argv) != 4:
        print("usage: check_hil.py CONSOLE_LOG LOG_DIR HIL_YAML", file=sys.stderr)
        return 2
    console_path, log_dir, config_path = Path(sys.argv[1]), Path(sys.argv[2]), Path(sys.argv[3])
    found = sections(console_path.read_text(errors="replace"))
    print("guest:")
    for name in ("modules", "socketcan-unit-tests", "can-probe", "run", "archive"):
        check(name in found, f"section {name} reported (rc={found.get(name, ('', None))[1]})")
    text, rc = found.get("modules", ("", -1))
    check(rc == 0 and "vcan0" in text, "CAN modules loaded, vcan0 up")

    print("SocketCAN unit tests (skipped on the host):")
    text, rc = found.get("socketcan-unit-tests", ("", -1))
    check(rc == 0, f"drivers_tests --gtest_filter=SocketCan* exited {rc}")
    check("[       OK ] SocketCanBus.LoopsAFrameBackOnVcan0" in text, "LoopsAFrameBackOnVcan0 ran and passed")
    check("SKIPPED" not in text, "no test skipped")

    print("handctl can-probe --can vcan0:")
    text, rc = found.get("can-probe", ("", -1))
    check(rc == 0, f"can-probe exited {rc}")
    check("hand complete: F1, F2, F3 and spread answer" in text, "hand complete")
    ready = re.findall(r"^(1[1-4]) .* 2 READY +BHAND", text, re.M)
    check(sorted(ready) == ["11", "12", "13", "14"], f"nodes READY with ROLE BHAND: {ready}")
    check_bring_up("probe CAN log", read_can_log(log_dir / "probe.can"))

    try:
        check_run(found, log_dir, config_path)
    except (OSError, ValueError, KeyError) as problem:
        check(False, f"run: guest output missing or unreadable: {problem}")
    if failures:
        print(f"HIL FAILED: {len(failures)} check(s)")
        return 1
    print("HIL PASSED")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Paper 000 experiment S000-1: four followers track a target through a narrow road.

Per follower R2-R5, the share of samples within 8 cm and within 10 cm of its
desired position (TRUE pose against the slot computed from the TRUE target
pose and the formation of the moment), sampled at the robot's coordination
events from the formation's first forming on (as the paper counts; formed:
every follower within 10 cm of its slot at once, ours), and also every
control cycle T; median and worst over the seeds; the bound (a point at
v_max straight for the slot, from the truth) and ours / bound, and, on the
paper's line, the bound under each reading of the paper's metric; then contacts and the
minimum separation, and the ablation lines (no tags, no self-assessment,
no potential field), and our extensions (target prediction, the potential
field's guard, heading correction between tag fixes).

    tools/exp/exp_000.py arena [--seeds N] [--jobs J] [--bus]   scenarios/paper000_track.yaml in the arena (make exp-000)
    tools/exp/exp_000.py kin   [--seeds N] [--jobs J] [--bus]   the same on the arena's kinematic engine (make exp-000-kin)
    tools/exp/exp_000.py avr   [--seeds N]                      AVR followers beside all host-built (make exp-000 AVR=1)

The arena mode runs each line's scenario (S000-1 as written, or with the
section switched that the line names: no rfid, formation.self_assessment,
repulsion false, our extensions on) through the launcher, in one process
(tools/launch/run.py --in-process; --bus: the processes on LCM, the same truth
hashes), J seeds at once (default 2), reads each run's bus log (the truth of SIM_TICK,
the FORMATION_CMD decisions, the robots' statuses for the coordination
events) and the validator's contacts and separation (summary.json), and
prints the issue's lines; the run folder build/exp000/<time>/ holds every
run, the figures (the paths like the paper's Fig. 8, the slot error over
time, both for seed 1 of the paper's laws and of our best line; into
docs/img/ only with DOCS_IMG=1, make docs-img) and results.json (the table
make report reads). Exit 1 when the issue's bar is missed by every line
(each miss printed), 0 when a line holds it.
The kin mode is the same with `physics: {engine: kinematic}` (1 ms steps)
written into each run's scenario (tools/launch/run.py --kinematic): ideal unicycles (the wheels turn at
their commanded speed at once), bodies as discs kept off each other, the
walls and O1, the same firmware, radio medium, tags, disturbance and
command center, the robots deciding the switches; build/exp000-kin/<time>/ (figures paper000_kin_*.png there).
"""
import argparse
import concurrent.futures
import csv
import datetime
import math
import os
import re
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENARIO = os.path.join(ROOT, "scenarios", "paper000_track.yaml")
PAPER = {2: (96.3, 100.0), 3: (88.9, 92.6), 4: (72.7, 83.3), 5: (68.2, 81.8)}   # % within 8 cm, 10 cm
FOLLOWERS = (2, 3, 4, 5)
TARGET = 1
CYCLE_MS = 1000


def slot_error_mm(row):
    """|p_true - p_d| with p_d by eq 9 from the TRUE target pose and the slot offset."""
    c, s = math.cos(row["tth"]), math.sin(row["tth"])
    xd = row["tx"] + row["fwd"] * c - row["left"] * s
    yd = row["ty"] + row["fwd"] * s + row["left"] * c
    return math.hypot(row["x"] - xd, row["y"] - yd)


FORMED_MM = 100.0   # formed: every follower within the paper's looser "fine" (10 cm) of its slot at once (ours)
NEVER = math.inf    # formed_ms() of a run whose formation never formed: no sample counts


def formed_ms(rows, err=None):
    """The formation's first forming, from which the paper counts ("From the formation firstly forming on"):
    the first sample time [ms] at which every follower is within FORMED_MM of its slot at once (the paper does
    not say what "formed" is; ours: its own 10 cm, all four together), NEVER if that never happens. rows: {id:
    rows} on common sample times; err(row): a row's error (default slot_error_mm)."""
    err = err or slot_error_mm
    by_t = {}
    for rid in FOLLOWERS:
        for r in rows.get(rid, []):
            if r["formation"] > 0:
                by_t.setdefault(r["t_ms"], []).append(err(r))
    return next((t for t in sorted(by_t) if len(by_t[t]) == len(FOLLOWERS) and max(by_t[t]) < FORMED_MM), NEVER)


def shares(rows, from_ms=None):
    """Per robot: (% < 80 mm, % < 100 mm, n) at coordination events and every cycle; rows are one robot's, in
    time order. Counted from from_ms on (the paper's metric: from_ms = formed_ms() of the run, the formation's
    first forming; NEVER: no sample, 0 %), or with from_ms None from this robot's own first sample under 100 mm
    (ours: the reading exp_000 used before)."""
    out = {}
    for kind, pick in (("event", lambda r: r["event"] == 1), ("cycle", lambda r: r["t_ms"] % CYCLE_MS == 0)):
        if from_ms is None:
            errs = [slot_error_mm(r) for r in rows if r["formation"] > 0 and pick(r)]
            first = next((i for i, e in enumerate(errs) if e < 100.0), None)
            errs = errs[first:] if first is not None else []
        else:
            errs = [slot_error_mm(r) for r in rows if r["formation"] > 0 and pick(r) and r["t_ms"] >= from_ms]
        out[kind] = share_of(errs)
    return out


def share_of(errs):
    """(% < 80 mm, % < 100 mm, n) of a list of errors [mm]; (0, 0, 0) when empty."""
    n = len(errs)
    return (100.0 * sum(e < 80.0 for e in errs) / n if n else 0.0,
            100.0 * sum(e < 100.0 for e in errs) / n if n else 0.0, n)


def read_csv(path):
    rows = {i: [] for i in FOLLOWERS}
    with open(path) as f:
        for r in csv.DictReader(f):
            row = {k: float(v) for k, v in r.items()}
            for k in ("t_ms", "id", "formation", "fwd", "left", "event"):
                row[k] = int(row[k])
            rows[row["id"]].append(row)
    return rows


def lcm_types():
    """lcm-gen's Python module of lcmtypes/ (make build writes it): the messages' constants, defined once there."""
    path = os.path.join(ROOT, "build", "lcmtypes", "python")
    if path not in sys.path:
        sys.path.insert(0, path)
    from ftb import formation_cmd_t, radio_msg_t
    return formation_cmd_t, radio_msg_t


def shape_names():
    """{formation kind: its name} from formation_cmd_t's constants (LINE = 1, ...)."""
    f = lcm_types()[0]
    return {getattr(f, n.upper()): n for n in ("line", "column", "wedge", "diamond", "custom")}


def shape_slots(scenario, kind):
    """The slots of built-in formation kind for scenario's followers, from their one definition (formation_make,
    through formation-cmd --print): an object like a FORMATION_CMD (formation, robot_id, forward_mm, left_mm)."""
    import json
    import types
    p = subprocess.run([os.path.join(ROOT, "build", "bin", "formation-cmd"), "--scenario", scenario, "--shape",
                        shape_names()[kind], "--print"], capture_output=True, text=True, timeout=30)
    if p.returncode != 0:
        sys.exit("exp_000: formation-cmd --print failed (%d): %s" % (p.returncode, p.stderr.strip()))
    return types.SimpleNamespace(**json.loads(p.stdout))


def decisions(log, scenario=SCENARIO, followers=FOLLOWERS):
    """The formation decisions of a run, in time order: the command center's FORMATION_CMDs (by 0; the first copy
    of each seq) and the robots' own (radio KIND_FORMATION with peer_id 0: the decider's message, not a relay;
    by its robot id), each an object with utime, seq, formation, by and the slots (robot_id, forward_mm,
    left_mm)."""
    import types
    sys.path[:0] = [os.path.join(ROOT, "tools", d) for d in ("launch", "log", "bench")]
    import lcmlog
    out, seen, shapes, names = [], set(), {}, shape_names()
    kind_formation = lcm_types()[1].KIND_FORMATION   # a robot's formation decision (arg: its seq)
    chans = {"FORMATION_CMD"} | {"RADIO_R%02d" % i for i in followers}
    for ch, _, m in lcmlog.messages(log, chans):
        if ch == "FORMATION_CMD":
            if ("cc", m.seq) not in seen:
                seen.add(("cc", m.seq))
                out.append(types.SimpleNamespace(utime=m.utime, seq=m.seq, formation=m.formation, by=0,
                                                 robot_id=list(m.robot_id), forward_mm=list(m.forward_mm),
                                                 left_mm=list(m.left_mm)))
        elif m.kind == kind_formation and m.peer_id == 0 and m.formation in names:
            if m.formation not in shapes:
                shapes[m.formation] = shape_slots(scenario, m.formation)
            sh = shapes[m.formation]
            out.append(types.SimpleNamespace(utime=m.utime, seq=m.arg, formation=m.formation, by=m.from_id,
                                             robot_id=sh.robot_id, forward_mm=sh.forward_mm, left_mm=sh.left_mm))
    out.sort(key=lambda d: d.utime)
    return out


def switches(log, scenario=SCENARIO):
    """[(t_s, shape, by)] of a run's switches: every decision after the start (by: "R<n>" the robot that decided,
    "cc" the command center or a user's formation-cmd)."""
    names = shape_names()
    return [(d.utime * 1e-6, names.get(d.formation, "?"), "R%d" % d.by if d.by else "cc")
            for d in decisions(log, scenario)[1:]]


def arena_rows(log, sample_ms=100, scenario=SCENARIO, followers=FOLLOWERS):
    """The rows of read_csv() from a run's bus log, one per follower (S000-1's, or those given) every sample_ms:
    the TRUE poses (SIM_TICK truth), the formation in force (the decisions(), each from the
    tick after it was sent, newest seq first), and event = 1 where
    the robot's status counts a coordination event (A6) since its previous status
    (statuses come every 100 ms, so an event is sampled up to 100 ms after it)."""
    import struct
    sys.path[:0] = [os.path.join(ROOT, "tools", d) for d in ("launch", "log", "bench")]
    import lcmlog
    cmds, status, ticks = decisions(log, scenario, followers), {i: [] for i in followers}, []
    for _, _, ch, data in lcmlog.events(log):
        if ch == "SIM_TICK":
            utime = struct.unpack(">q", data[8:16])[0]
            if utime % (sample_ms * 1000) == 0:
                ticks.append(lcmlog.decode(data))
        elif ch.startswith("STATUS_R") and int(ch[8:]) in followers:
            m = lcmlog.decode(data)
            status[m.robot_id].append((m.utime, m.coord_events))
    rows = {i: [] for i in followers}
    in_force, seq, k = None, None, 0
    last_events, at = {i: 0 for i in followers}, {i: 0 for i in followers}
    for t in ticks:
        if t.tick < 1:
            continue
        while k < len(cmds) and cmds[k].utime < t.utime:
            if seq is None or ((cmds[k].seq - seq) & 0xffff) - (0x10000 if ((cmds[k].seq - seq) & 0x8000) else 0) > 0:
                in_force, seq = cmds[k], cmds[k].seq
            k += 1
        truth = {p.robot_id: p for p in t.truth}
        tgt = truth[TARGET]
        t_ms = t.utime // 1000
        for rid in followers:
            p = truth[rid]
            st = status[rid]
            while at[rid] < len(st) and st[at[rid]][0] <= t.utime:   # the statuses up to this tick
                at[rid] += 1
            ev = st[at[rid] - 1][1] if at[rid] else 0
            event = int(ev > last_events[rid])
            last_events[rid] = ev
            slot = list(in_force.robot_id).index(rid) if in_force is not None and rid in in_force.robot_id else -1
            rows[rid].append({"t_ms": t_ms, "id": rid, "x": p.x_mm, "y": p.y_mm, "th": p.theta_rad,
                              "tx": tgt.x_mm, "ty": tgt.y_mm, "tth": tgt.theta_rad,
                              "formation": in_force.formation if slot >= 0 else 0,
                              "fwd": in_force.forward_mm[slot] if slot >= 0 else 0,
                              "left": in_force.left_mm[slot] if slot >= 0 else 0, "event": event})
    return rows


# the arena's lines: (label, scenario edits); edits are formation keys to set, "rfid": None drops the tags
ARENA_LINES = [("paper's laws", {}),
               ("paper's laws, switches decided by the command center (ours)", {"switch_by": "command_center"}),
               ("paper's laws, d_safe from the footprint (ours, as our tracking lines have it)",
                {"footprint_d_safe": "true"}),
               ("without tags", {"rfid": None}),
               ("without radio (no self-assessment)", {"self_assessment": "false"}),
               ("without potential field", {"repulsion": "false"}),
               ("ours: + target prediction + guard", {"predict": "true", "guard": "true"}),
               ("ours: tracking every tick", {"track": "true"}),
               ("ours: tracking every tick + column on the target's trail", {"track": "true", "trail": "true"})]
V_MAX_MM_S = 125.0   # S000-1's v_max


def chaser(rows, v_max_mm_s=V_MAX_MM_S):
    """A bound from the truth (ours): rows with x, y replaced by a point that starts where the robot is and
    moves at v_max straight for the slot (eq 9 from the TRUE target pose) between samples."""
    out, x, y = [], rows[0]["x"], rows[0]["y"]
    for i, r in enumerate(rows):
        dt = (r["t_ms"] - rows[i - 1]["t_ms"]) * 1e-3 if i else 0.0
        c, s = math.cos(r["tth"]), math.sin(r["tth"])
        xd, yd = r["tx"] + r["fwd"] * c - r["left"] * s, r["ty"] + r["fwd"] * s + r["left"] * c
        d = math.hypot(xd - x, yd - y)
        step = min(d, v_max_mm_s * dt)
        if d > 0:
            x, y = x + step * (xd - x) / d, y + step * (yd - y) / d
        out.append(dict(r, x=x, y=y))
    return out


def step_goals(rows, v_max_mm_s=V_MAX_MM_S, step_ms=CYCLE_MS):
    """The step's-goal reading (ours) of the paper's "distance between the actual and desired position": a point
    that starts where the robot is, takes at each step's start the slot of that moment (eq 9 from the TRUE target
    pose) as its goal and moves straight for it at v_max, at most v_max * step a step; the row at each step's end
    with the error against that step's goal. Rows of one robot, in time order."""
    out, x, y, goal = [], rows[0]["x"], rows[0]["y"], None
    for r in rows:
        if r["t_ms"] % step_ms:
            continue
        if goal is not None:
            out.append(dict(r, x=x, y=y, goal=goal))
        c, s = math.cos(r["tth"]), math.sin(r["tth"])
        goal = (r["tx"] + r["fwd"] * c - r["left"] * s, r["ty"] + r["fwd"] * s + r["left"] * c) \
            if r["formation"] > 0 else None
        if goal:
            d = math.hypot(goal[0] - x, goal[1] - y)
            step = min(d, v_max_mm_s * step_ms * 1e-3)
            if d > 0:
                x, y = x + step * (goal[0] - x) / d, y + step * (goal[1] - y) / d
    return [r for r in out if r["goal"] is not None]


def goal_error_mm(r):
    return math.hypot(r["x"] - r["goal"][0], r["y"] - r["goal"][1])


# The bound (a follower that moves perfectly, from the truth) under each reading of the paper's metric that we
# found in its text; each at the paper's line's samples. (label, function of the run's rows -> {id: share_of()})
def _bound_formed(rows):
    ch = {rid: chaser(rows[rid]) for rid in FOLLOWERS}
    t0 = formed_ms(ch)
    return {rid: shares(ch[rid], t0)["event"] for rid in FOLLOWERS}


def _bound_own(rows):
    return {rid: shares(chaser(rows[rid]))["event"] for rid in FOLLOWERS}


def _bound_each_formation(rows):
    """Each formation counted from its own forming: after a switch, the samples until every chaser is within
    FORMED_MM of its new slot are left out."""
    ch = {rid: chaser(rows[rid]) for rid in FOLLOWERS}
    kinds = sorted({r["formation"] for rid in FOLLOWERS for r in ch[rid] if r["formation"] > 0})
    out = {rid: [] for rid in FOLLOWERS}
    for k in kinds:
        part = {rid: [r for r in ch[rid] if r["formation"] == k] for rid in FOLLOWERS}
        t0 = formed_ms(part)
        for rid in FOLLOWERS:
            out[rid] += [slot_error_mm(r) for r in part[rid] if r["event"] == 1 and r["t_ms"] >= t0]
    return {rid: share_of(out[rid]) for rid in FOLLOWERS}


def _bound_goal(v_max_mm_s, step_ms):
    def f(rows):
        g = {rid: step_goals(rows[rid], v_max_mm_s, step_ms) for rid in FOLLOWERS}
        t0 = formed_ms(g, goal_error_mm)
        return {rid: share_of([goal_error_mm(r) for r in g[rid] if r["t_ms"] >= t0]) for rid in FOLLOWERS}
    return f


BOUND_READINGS = [
    ("the paper's metric: at each event, eq 9's slot, from the formation's first forming (v_max 125 mm/s)",
     _bound_formed),
    ("as above, each robot from its own first sample under 10 cm (ours, exp_000's earlier reading)", _bound_own),
    ("each formation from its own forming (the samples of each switch's re-forming left out)", _bound_each_formation),
    ("the step's goal: the slot at the step's start, measured at its end (T 1 s, v_max 125 mm/s)",
     _bound_goal(V_MAX_MM_S, CYCLE_MS)),
    ("the step's goal with T 0.5 s, v_max 250 mm/s (still 12.5 cm a step, the paper's 4 % note)",
     _bound_goal(2 * V_MAX_MM_S, CYCLE_MS // 2)),
]


def reaches_paper(med):
    """The robots whose bound {id: (s8, s10)} falls below the paper's share within 8 or 10 cm."""
    return [rid for rid in FOLLOWERS if med[rid][0] < PAPER[rid][0] or med[rid][1] < PAPER[rid][1]]


def report_readings(per_seed_readings, table=None):
    """The bound under each reading, medians over the seeds, with the robots that stay below the paper's shares."""
    print("  the bound under each reading of the paper's metric (ours; a point at the slot's pace from the truth, "
          "on the paper's line's runs; R2 / R3 / R4 / R5 within 8 cm | within 10 cm):")
    reached = []
    for k, (label, _) in enumerate(BOUND_READINGS):
        med = {rid: (statistics.median(ps[k][rid][0] for ps in per_seed_readings),
                     statistics.median(ps[k][rid][1] for ps in per_seed_readings)) for rid in FOLLOWERS}
        short = reaches_paper(med)
        got = "%s | %s" % (" / ".join("%.1f" % med[rid][0] for rid in FOLLOWERS),
                           " / ".join("%.1f" % med[rid][1] for rid in FOLLOWERS))
        verdict = "reaches the paper's shares" if not short else \
            "below the paper's for " + ", ".join("R%d" % rid for rid in short)
        print("    %s: %s  [%s]" % (label, got, verdict))
        if not short:
            reached.append(label)
        if table is not None:
            table.row("bound under a reading: %s" % label, "%s | %s" % (
                " / ".join("%.1f" % PAPER[rid][0] for rid in FOLLOWERS),
                " / ".join("%.1f" % PAPER[rid][1] for rid in FOLLOWERS)), got,
                "median of %d seed(s), the paper's line's runs" % len(per_seed_readings),
                "S000-1 reconstructed (assumed); the reading (ours)", verdict)
    print("    %s" % ("a reading under which the bound reaches the paper's shares: " + "; ".join(reached) if reached
                      else "no reading lets a follower that moves perfectly reach the paper's shares on S000-1 as "
                           "reconstructed: the target's turns in place and the switches move the slots faster than "
                           "v_max (docs/paper000.md)"))
    return reached


def variant(text, edits):
    """S000-1's text with a line's edits: formation keys set, the rfid section dropped."""
    for key, value in edits.items():
        if key == "switch_by":
            text = re.sub(r"^    by: .*$", "    by: %s" % value, text, count=1, flags=re.M) if \
                re.search(r"^    by: ", text, re.M) else text.replace("\n  switch:\n", "\n  switch:\n    by: %s\n" % value, 1)
        elif key == "rfid":
            text = re.sub(r"^rfid:\n(?:  .*\n)*", "", text, flags=re.M)
        else:
            text = text.replace("\nformation:\n", "\nformation:\n  %s: %s\n" % (key, value), 1)
    return text


def run_arena(scenario, seed, runs_dir, in_process=True):
    """One seed of one line in the arena: (rows by robot, robot-robot and robot-obstacle contacts, min
    separation [mm], [(t_s, shape)] switches, truth hash)."""
    import runlib
    run_dir, s = runlib.measured_run(scenario, "--seed", str(seed), runs_dir=runs_dir, in_process=in_process)
    rows = arena_rows(os.path.join(run_dir, "bus.lcmlog"), scenario=scenario)
    v = s["validator"]
    sw = switches(os.path.join(run_dir, "bus.lcmlog"), scenario)
    chasers = {rid: chaser(rows[rid]) for rid in FOLLOWERS}
    t_form, t_bound = formed_ms(rows), formed_ms(chasers)
    return rows, v["robot_robot_contacts"], v["robot_obstacle_contacts"] + v["robot_wall_contacts"], \
        v["min_separation_mm"], sw, s["truth_hash"], {rid: shares(chasers[rid], t_bound) for rid in FOLLOWERS}, \
        t_form, {rid: shares(rows[rid]) for rid in FOLLOWERS}, [f(rows) for _, f in BOUND_READINGS]


def formed_line(per_seed, seeds):
    """When the formation first formed, over the seeds: 'at 8.6-8.8 s in 20 of 20 seeds' (never: named)."""
    t = [ps[7] for ps in per_seed]
    got = [x * 1e-3 for x in t if x != NEVER]
    never = [sd for sd, x in zip(seeds, t) if x == NEVER]
    return ("at %.1f-%.1f s in %d of %d seeds" % (min(got), max(got), len(got), len(t)) if got else
            "in none of %d seeds" % len(t)) + ("; never in seed(s) %s (no sample counts: 0 %%)"
                                                % ",".join(map(str, never)) if never else "")


def report_arena(label, per_seed, seeds, table=None):
    """The issue's lines for one variant: per robot at events (paper beside) and every cycle (ours), counted from
    the formation's first forming, the chaser's shares at the same samples (the bound, ours, from the truth)
    and ours / bound, and each robot from its own first sample under 10 cm (ours, the earlier reading); its rows
    into table (results.py) if given."""
    print("%s  [%d seeds]" % (label, len(per_seed)))
    print("  formation first formed (every follower within 10 cm at once) %s" % formed_line(per_seed, seeds))
    medians = {}
    for rid in FOLLOWERS:
        for kind in ("event", "cycle"):
            s8 = [ps[0][rid][kind][0] for ps in per_seed]
            s10 = [ps[0][rid][kind][1] for ps in per_seed]
            worst = min(range(len(s8)), key=lambda i: (s8[i], s10[i]))
            if kind == "event":
                medians[rid] = (statistics.median(s8), statistics.median(s10))
                print("  R%d  within 8 cm: %5.1f %% (paper %.1f %%)  within 10 cm: %5.1f %% (paper %.1f %%)  "
                      "[%d seeds, worst %.1f %% (seed %d)]" % (rid, medians[rid][0], PAPER[rid][0], medians[rid][1],
                                                             PAPER[rid][1], len(s8), s8[worst], seeds[worst]))
            else:
                print("      every cycle: within 8 cm %5.1f %%, within 10 cm %5.1f %% (ours; worst %.1f %%)"
                      % (statistics.median(s8), statistics.median(s10), s8[worst]))
        b8 = statistics.median([ps[6][rid]["event"][0] for ps in per_seed])
        b10 = statistics.median([ps[6][rid]["event"][1] for ps in per_seed])
        ratio = "%.2f" % (medians[rid][0] / b8) if b8 > 0 else "-"
        print("      bound (ours, from the truth: a point at %.0f mm/s heading straight for the slot): within "
              "8 cm %5.1f %%, within 10 cm %5.1f %%; ours / bound (8 cm) %s" % (V_MAX_MM_S, b8, b10, ratio))
        o8 = statistics.median([ps[8][rid]["event"][0] for ps in per_seed])
        o10 = statistics.median([ps[8][rid]["event"][1] for ps in per_seed])
        print("      from its own first sample under 10 cm (ours, the earlier reading): within 8 cm %5.1f %%, "
              "within 10 cm %5.1f %%" % (o8, o10))
        if table is not None:
            m8, m10 = medians[rid]
            table.row("%s: R%d within 8 / 10 cm [%%]" % (label, rid), "%.1f / %.1f" % PAPER[rid],
                      "%.1f / %.1f" % (m8, m10), "median of %d seed(s), from the formation's first forming (%s); "
                      "bound (ours) %.1f / %.1f; ours / bound %s; from each robot's own first sample under 10 cm "
                      "(ours) %.1f / %.1f" % (len(per_seed), formed_line(per_seed, seeds), b8, b10, ratio, o8, o10),
                      "S000-1 reconstructed (assumed); formed = all four within 10 cm at once (ours)",
                      "met (>= the paper's)" if m8 >= PAPER[rid][0] and m10 >= PAPER[rid][1]
                      else "missed (< the paper's)")
    rr, ro = sum(ps[1] for ps in per_seed), sum(ps[2] for ps in per_seed)
    sep = min(ps[3] for ps in per_seed)
    print("  collisions: %d (robot-robot %d, robot-obstacle %d; over all seeds, the validator)" % (rr + ro, rr, ro))
    print("  min separation: %.1f mm (between the footprint discs, worst seed %d)"
          % (sep, seeds[min(range(len(per_seed)), key=lambda i: per_seed[i][3])]))
    sw, by = {}, {}
    for ps in per_seed:
        for t, f, who in ps[4]:
            sw.setdefault(f, []).append(t)
            by.setdefault(f, {}).setdefault(who, 0)
            by[f][who] += 1
    print("  switches: " + (", ".join("%s in %d seeds at %.1f-%.1f s (decided by %s)"
                                      % (f, len(ts), min(ts), max(ts),
                                         ", ".join("%s x%d" % kv for kv in sorted(by[f].items())))
                                      for f, ts in sw.items()) or "none"))
    if table is not None:
        table.row("%s: contacts (robot-robot, robot-obstacle), min separation" % label, None,
                  "%d, %d; %.1f mm" % (rr, ro, sep), "%d seed(s), the validator" % len(per_seed), "",
                  "held (our bar: 0)" if not rr + ro else "missed (our bar: 0)")
        table.row("%s: switches (who decided)" % label, "line -> column -> wedge, decided by the robots",
                  "; ".join("%s in %d seeds at %.1f-%.1f s by %s" % (f, len(ts), min(ts), max(ts),
                                                                   ", ".join("%s x%d" % kv for kv in sorted(by[f].items())))
                            for f, ts in sw.items()) or "none",
                  "", "thresholds 300 mm / y 1750 mm (assumed)")
    missed = ["%s: R%d within 8 cm %.1f %% < 99 %% (median seed)" % (label, rid, m[0])
              for rid, m in medians.items() if m[0] < 99.0]
    missed += ["%s: R%d within 10 cm %.1f %% < 100 %% (median seed)" % (label, rid, m[1])
               for rid, m in medians.items() if m[1] < 100.0]
    if rr + ro:
        missed.append("%s: %d contacts over %d seeds (bar: 0): seeds %s" % (
            label, rr + ro, len(per_seed), [seeds[i] for i, ps in enumerate(per_seed) if ps[1] + ps[2]]))
    return missed


def arena(a, kinematic=False):
    """make exp-000: every line of ARENA_LINES in the arena (kinematic: on its kinematic engine, make
    exp-000-kin); the paper's line and our last (best) line over --seeds, the others over --side-seeds."""
    sys.path[:0] = [os.path.join(ROOT, "tools", d) for d in ("launch", "log", "bench")]
    import runlib
    import lcmlog
    lcmlog.types()                        # load the generated types once, before the threads read logs
    stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
    out = os.path.join(ROOT, "build", "exp000-kin" if kinematic else "exp000", stamp)
    os.makedirs(out, exist_ok=True)
    text = open(SCENARIO).read()
    runlib.KINEMATIC = kinematic   # run.py --kinematic: physics: {engine: kinematic} in each run's scenario
    print("S000-1 in the arena (%s, each robot's firmware, %s); paper figures in ()"
          % ("kinematic engine: ideal unicycles" if kinematic else "ODE",
             "lockstep LCM" if a.bus else "one process, the lockstep's order"))
    print("metric: TRUE position against the slot from the TRUE target pose and the formation in force, at each "
          "robot's coordination events from the formation's first forming on, as the paper counts (formed: every "
          "follower within 10 cm of its slot at once, ours), and every cycle T = 1 s (ours)")
    print("S000-1 as reconstructed (assumed): the target's path and speed, the triggers, T = 1 s, v_max = 125 mm/s, "
          "d_safe = 250 mm; the paper gives the target's start and end, the followers' starts, the 0-0.5 disturbance "
          "per step and the metric")
    sys.path.insert(0, os.path.join(ROOT, "tools", "exp"))
    import results
    res = results.Results("000", "Cen & Zhou: distributed formation tracking with electronic tags (S000-1)")
    res.note("S000-1 is our reconstruction (assumed): the target's path and speed, the switch thresholds, T = 1 s, "
             "v_max = 125 mm/s and d_safe = 250 mm are ours; the paper gives the target's start and end, the "
             "followers' starts, the 0-0.5 disturbance per step and the metric (distance to the desired position "
             "from the formation's first forming, within 8 and 10 cm; formed = every follower within 10 cm of its slot "
             "at once is ours). The bound (ours) is a point that moves at v_max straight for its slot, from the "
             "truth: no follower does better on these samples. The bound lines under each reading of the "
             "paper's metric say whether any reading lets it reach the paper's shares.")
    table = res.table("S000-1: share of samples within 8 / 10 cm of the desired position, per follower",
                      "%s; each robot's firmware, the switches decided by the robots unless the line says otherwise; "
                      "at each robot's coordination events from the formation's first forming"
                      % ("the arena's kinematic engine" if kinematic else "ODE arena"))
    missed = []
    for i, (label, edits) in enumerate(ARENA_LINES):
        main_line = i in (0, len(ARENA_LINES) - 1)
        seeds = list(range(1, (a.seeds if main_line else min(a.seeds, a.side_seeds)) + 1))
        path = os.path.join(out, "line%d.yaml" % i)
        with open(path, "w") as f:
            f.write(variant(text, edits))
        runs = os.path.join(out, "line%d" % i)
        with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
            done = list(pool.map(lambda sd: run_arena(path, sd, runs, not a.bus), seeds))
        per_seed = [({rid: shares(r[0][rid], r[7]) for rid in FOLLOWERS},) + r[1:] for r in done]
        line_missed = report_arena(label, per_seed, seeds, table)
        if i == 0:
            reached = report_readings([ps[9] for ps in per_seed], table)
            res.note("The bound under each reading of the paper's metric (%d seed(s) of the paper's line): %s" % (
                len(per_seed), ("it reaches the paper's shares under: " + "; ".join(reached)) if reached else
                "under none does it reach the paper's shares. R2's 100 % within 10 cm allows no sample after the "
                "forming more than 10 cm off, but S000-1's target turns in place (63, -63 and 16 deg; ours), which "
                "swings R2's line slot, 400 mm out, by 0.42 m in about 1 s, and each switch moves the slots by "
                "up to 1.3 m, at v_max = 125 mm/s (ours); so S000-1 as reconstructed stays, labelled assumed, and "
                "the readings are reported beside it (docs/paper000.md)"))
        for sd, r in zip(seeds, done):
            res.hash("%s, seed %d" % (label, sd), r[5])
        if main_line:
            plot(done[0][0], done[0][4], out, "S000-1 %s, %s, seed %d: true paths"
                 % ("kinematic" if kinematic else "arena", label, seeds[0]),
                 "paper000_" + ("kin_" if kinematic else "") + ("paper" if i == 0 else "ours"))
            missed = line_missed          # the bar: held by our best line, or missed
    figures = [(n, n) for n in ["paper000_%s%s_%s.png" % ("kin_" if kinematic else "", line, kind)
                                for line in ("paper", "ours") for kind in ("paths", "error")]]
    for name, _ in figures:
        res.figure(name, "S000-1, seed 1, %s: %s" % ("the paper's laws" if "_paper_" in name else "our best line",
                                                      "true paths like the paper's Fig. 8" if name.endswith("paths.png")
                                                      else "slot error over time"))
    res.write(out)
    return runlib.finish(out, missed, "000", figures)


def plot(rows, switches, out_dir, title, prefix="paper000"):
    """Fig. 8 of the paper, redrawn: S000-1's walls, O1 and tags (as in scenarios/paper000_track.yaml),
    the true paths, formation snapshots (the target and its followers joined); and each follower's true slot
    error over time. Files prefix_paths.png and prefix_error.png in out_dir."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle
    fig, ax = plt.subplots(figsize=(7, 7))
    for x in range(150, 3000, 300):
        for y in range(150, 3000, 300):
            ax.plot(x / 10, y / 10, marker="s", ms=2, color="0.75", ls="none")
    for (x0, y0, x1, y1), name in (((0, 1700, 1250, 1900), "W1"), ((1750, 1700, 3000, 1900), "W2"),
                                   ((550, 1000, 800, 1250), "O1")):
        ax.add_patch(Rectangle((x0 / 10, y0 / 10), (x1 - x0) / 10, (y1 - y0) / 10, color="0.4"))
        ax.text((x0 + x1) / 20, (y0 + y1) / 20, name, color="w", ha="center", va="center")
    r0 = rows[2]
    ax.plot([r["tx"] / 10 for r in r0], [r["ty"] / 10 for r in r0], "k-", lw=2, label="target (true)")
    colours = {2: "tab:blue", 3: "tab:orange", 4: "tab:green", 5: "tab:red"}
    for rid in FOLLOWERS:
        ax.plot([r["x"] / 10 for r in rows[rid]], [r["y"] / 10 for r in rows[rid]], color=colours[rid], lw=1,
                label="R%d (true)" % rid)
    at = {rid: {r["t_ms"]: r for r in rows[rid]} for rid in FOLLOWERS}
    for t_snap in (2000, 12000, 24000, 36000, 48000, 60000):
        snap = [at[rid][t_snap] for rid in FOLLOWERS if t_snap in at[rid]]
        tr = snap[0] if len(snap) == len(FOLLOWERS) else None
        if tr:
            for r in snap:
                ax.plot([tr["tx"] / 10, r["x"] / 10], [tr["ty"] / 10, r["y"] / 10], "-", color="0.5", lw=0.6)
            ax.plot([tr["tx"] / 10] + [r["x"] / 10 for r in snap], [tr["ty"] / 10] + [r["y"] / 10 for r in snap],
                    "o", ms=4, color="k", mfc="none")
            ax.text(tr["tx"] / 10 + 3, tr["ty"] / 10 + 3, "%d s" % (t_snap // 1000), fontsize=7)
    ax.set_xlim(0, 300)
    ax.set_ylim(0, 300)
    ax.set_aspect("equal")
    ax.set_xlabel("x (cm)")
    ax.set_ylabel("y (cm)")
    ax.set_title(title + "\n" + ", ".join("%s at %s s%s" % (sw[1], sw[0], " by %s" % sw[2] if len(sw) > 2 else "")
                                          for sw in switches), fontsize=9)
    ax.legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, prefix + "_paths.png"), dpi=110)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for rid in FOLLOWERS:
        ax.plot([r["t_ms"] / 1000 for r in rows[rid]], [slot_error_mm(r) / 10 for r in rows[rid]],
                color=colours[rid], lw=1, label="R%d" % rid)
    ax.axhline(8, color="0.5", ls="--", lw=0.8)
    ax.axhline(10, color="0.5", ls=":", lw=0.8)
    ax.set_ylim(0, 40)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("true slot error (cm)")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, prefix + "_error.png"), dpi=110)
    plt.close(fig)


# make exp-000 AVR=1: paper 000's laws with AVR followers (the AVR HAL reads no tag and no range sensor yet,
# so not S000-1 itself: its robot, radio and laws in the open, scenarios/paper000_avr.yaml)
AVR_SCENARIO = os.path.join(ROOT, "scenarios", "paper000_avr.yaml")
AVR_FOLLOWERS = (2, 3)


def avr_twin(text):
    """The AVR formation scenario's text all host-built (its followers' board and modes keys dropped), and how
    many followers were on the AVR."""
    text, n = re.subn(r"board: uno, modes: \[formation\], ", "", text)
    return text.replace("name: paper000_avr", "name: paper000_avr_host"), n


def formation_numbers(log, followers=AVR_FOLLOWERS, from_ms=10000):
    """Per follower (mean, last) of its true slot error [mm] in the line from from_ms on, and its samples in the line."""
    rows = arena_rows(log, scenario=AVR_SCENARIO, followers=followers)
    out = {}
    for rid in followers:
        e = [(r["t_ms"], slot_error_mm(r)) for r in rows[rid] if r["formation"] == 1]
        late = [x for t, x in e if t >= from_ms]
        out[rid] = (statistics.mean(late) if late else math.inf, e[-1][1] if e else math.inf, len(e))
    return out


def avr_statuses(stderr_text):
    """{robot: (statuses, broadcasts, bad frames)} from the AVR runner's summary lines (sim/avrsim)."""
    return {int(r): (int(a), int(b), int(c)) for r, a, b, c in re.findall(
        r"^R(\d\d): AVR \S+ .* simulated: (\d+) statuses, (\d+) broadcasts, (\d+) bad frames", stderr_text, re.M)}


def avr(a):
    """make exp-000 AVR=1: per seed, the formation with its followers on their ATmega328P images beside the same
    seed all host-built: each follower's mean true slot error from 10 s on, contacts, the AVRs' statuses."""
    sys.path[:0] = [os.path.join(ROOT, "tools", d) for d in ("launch", "log", "bench")]
    import runlib
    out = os.path.join(ROOT, "build", "exp000-avr", datetime.datetime.now().strftime("%Y%m%d-%H%M%S"))
    os.makedirs(out, exist_ok=True)
    text, n = avr_twin(open(AVR_SCENARIO).read())
    host = os.path.join(out, "paper000_avr_host.yaml")
    with open(host, "w") as f:
        f.write(text)
    print("paper 000's laws, R02 and R03 on their ATmega328P images (Uno) in simavr, beside the same seed all "
          "host-built (%s: %d AVR followers; the AVR reads no tags or range sensors yet, so no S000-1 road); "
          "mean true slot error from 10 s on, in the line" % (os.path.relpath(AVR_SCENARIO, ROOT), n))
    missed, diffs = [], []
    for seed in range(1, a.seeds + 1):
        got = {}
        for label, path in (("host", host), ("avr", AVR_SCENARIO)):
            run_dir, s = runlib.measured_run(path, "--seed", str(seed), runs_dir=out, in_process=False)
            v = s["validator"]
            got[label] = (formation_numbers(os.path.join(run_dir, "bus.lcmlog")),
                          v["robot_robot_contacts"] + v["robot_wall_contacts"] + v["robot_obstacle_contacts"],
                          avr_statuses(open(os.path.join(run_dir, "stderr.txt")).read()))
        (h, hc, _), (e, ac, st) = got["host"], got["avr"]
        print("  seed %2d: %s; contacts %d (host-built %d); AVR statuses / broadcasts / bad frames %s"
              % (seed, ", ".join("R%02d %.1f mm (host-built %.1f, end %.1f / %.1f)" % (r, e[r][0], h[r][0], e[r][1],
                                                                                      h[r][1]) for r in AVR_FOLLOWERS),
                 ac, hc, ", ".join("R%02d %d/%d/%d" % ((r,) + st[r]) for r in sorted(st))))
        sys.stdout.flush()
        diffs += [e[r][0] - h[r][0] for r in AVR_FOLLOWERS]
        if ac or hc or sorted(st) != list(AVR_FOLLOWERS):
            missed.append("seed %d: contacts %d (host-built %d), AVR lines %s" % (seed, ac, hc, sorted(st)))
    print("AVR followers: mean slot error minus the host-built twin's %+.1f .. %+.1f mm over %d seeds; contacts in %d "
          "seeds" % (min(diffs), max(diffs), a.seeds, len(missed)))
    for m in missed:
        print("missed: " + m)
    print("run folder: %s" % out)
    return 1 if missed else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mode", choices=("kin", "arena", "avr"), help="arena: ODE (make exp-000); kin: the arena's "
                    "kinematic engine (make exp-000-kin); avr: followers on their AVR images beside all host-built "
                    "(make exp-000 AVR=1)")
    ap.add_argument("--seeds", type=int, default=20, help="seeds 1..N (default 20)")
    ap.add_argument("--jobs", type=int, default=2, help="seeds run at once (default 2)")
    ap.add_argument("--side-seeds", type=int, default=5,
                    help="seeds of the ablation and intermediate lines (default 5; the paper's line and "
                         "our best run all --seeds)")
    ap.add_argument("--bus", action="store_true", help="run the processes on LCM (tools/launch/run.py without "
                                                       "--in-process; the same truth hashes, slower)")
    a = ap.parse_args()
    if a.seeds < 1 or a.jobs < 1:
        sys.exit("exp_000: --seeds and --jobs must be >= 1")
    sys.exit(avr(a) if a.mode == "avr" else arena(a, kinematic=a.mode == "kin"))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Paper 001 experiments: Table 1 and the role switch, ours beside
the paper's (Kuppan Chetty, Singaperumal & Nagarajan).

    build/venv/bin/python tools/exp/exp_001.py [--out DIR]                 (make exp-001)
    build/venv/bin/python tools/exp/exp_001.py --kinematic [--out DIR]      (make exp-001 KIN=1)

By default in the lockstep ODE arena (in-process, tools/launch/run.py
--in-process), each robot running its own firmware in the leader-follower
mode (P3-DX model): Table 1 from the scenarios scenarios/paper001_t1..t7.yaml
under the conditions the paper's table states: role switching on, the errors
"before and after switching of roles" (one box per row, placed by a rule:
table_box(), checked against each file; the leader's state heard on the
arena's radio medium at 5 Hz with 5 % loss, 1 % wheel slip per tick, h =
114 mm by the robot's geometry), measured from the truth in each run's log
(SIM_TICK, read with tools/log/lcmlog.py) over 30-120 s before and after the
grant (lf_log.table_errors), one line per row beside the paper's, the mean
over all seven rows (theta_e re-derived so one definition serves every row;
the paper's theta_L - theta_F printed beside it), each row's switch times and
its errors split at the grant, the seven rows again without the box and the
switch (the table's runs until issue 24: a labelled variant), rows T5-T7
again with h = 50 mm (the value once fitted on T1-T4, so those rows are left
out), the truth hashes and T1 again (same seed, same hash); then the
role switch S001-E2 (scenarios/paper001_e2.yaml: request, grant, release
times beside the paper's, the settling of the separation after each switch,
tools/log/lf_log.py) and the same with noise over 5 seeds (--quick: 2).
The comparison as data in the run folder's results.json (tools/exp/
results.py, read by make report); plots of E2 into the run folder (into
docs/img too with DOCS_IMG=1).

--kinematic runs the same scenarios on the arena's kinematic engine instead
(tools/launch/run.py --kinematic: ideal unicycles, the same firmware, radio
medium, slip and loss), in one process, and adds Table 1's mean line without
our state prediction (predict: false) and in the centralized mode (mode:
centralized: the leader computes the follower's command and sends it; no box
and no switch there, as the loader does not combine it with role switching).

Exit 1 if a bar (docs/paper001_004.md) is missed (each miss is printed), 0
otherwise.
"""
import argparse
import datetime
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path[:0] = [os.path.join(ROOT, "tools", d) for d in ("launch", "log", "bench")]
import results  # noqa: E402  (tools/exp, beside this file)
ENGINE = "ODE arena"   # or the arena's kinematic engine (--kinematic: make exp-001 KIN=1)

# Table 1 [paper]: row, topology, l^d, phi^d, theta_e, |dl|, |dphi|, %l, %phi, %theta
PAPER = [
    ("T1", "parallel", 900, 270, 1.5, 22, 1.6, 2.4, 0.60, 0.45),
    ("T2", "parallel", 900, 270, 2.0, 18, 1.0, 2.0, 0.40, 0.50),
    ("T3", "parallel", 1000, 90, 2.0, 12, 0.6, 1.2, 0.70, 0.70),
    ("T4", "parallel", 1000, 90, 1.0, 16, 1.0, 1.6, 1.11, 0.30),
    ("T5", "collateral", 1000, 202, 2.0, 48, 1.0, 4.8, 0.50, 0.55),
    ("T6", "collateral", 1000, 135, 2.0, 30, 2.0, 3.0, 1.50, 0.50),
    ("T7", "collateral", 1000, 157, 1.0, 46, 2.0, 4.6, 1.26, 6.00),
]
PAPER_MEAN = (2.81, 0.82, 0.70)
PAPER_SWITCH = ([8.4, 26.0], [14.0, 30.0])
PAPER_SETTLING_S = 9.0
E2_DURATION_S = 45   # S001-E2's 40 s and 5 s more: the last release (~32 s) gets 9 s and more to settle


def pct(x, ref):
    return 100.0 * x / ref


def arena_stats(log, ld, phid, h_mm, t0_s=30.0):
    """Mean |l - l^d| [mm], |phi - phi^d| [deg], |theta_e| [deg] of R2's true
    front point (h_mm ahead of its axle) against R1's true axle centre and heading, over
    t >= t0_s, from the SIM_TICK truth of a run's log (lf_log.follow_errors)."""
    import lf_log
    dl, dphi, the, n = lf_log.follow_errors(log, 1, 2, ld, phid, h_mm, t0_s)
    if n == 0:
        sys.exit("exp_001: %s: no SIM_TICK with robots 1 and 2 after %g s" % (log, t0_s))
    return dl, dphi, the


# Table 1's obstacle, by a rule (ours, not fitted; the paper says only that its switches are for an obstacle
# "in the follower path"): one box of the paper's smaller size beside the path the follower's reference point
# runs on the leader's ideal circle (SafeWander's 160 mm/s, 4 deg/s from (0, 0) heading 0: the scenarios' start),
# at the place it reaches at TABLE_BOX_T_S (the middle of the 30-120 s statistics window), on the side away
# from the leader, its near edge on the follower's body edge (the P3-DX's 381 mm width): in the follower's
# sonars' reach (800 mm ahead), outside the leader's lane in every row (the follower's path comes as close as
# 180 mm to the leader's at phi^d 157 deg).
TABLE_BOX_MM = (200, 180)        # [paper]: the smaller of experiment 2's two boxes; long side along the path
TABLE_BOX_T_S = 75.0             # ours: the middle of the 30-120 s window
P3DX_WIDTH_MM = 381.0            # scenarios/models/p3dx.yaml chassis_width_mm
WANDER_MM_S, WANDER_DEG_S = 160.0, 4.0   # [paper]


def table_box(ld, phid_deg):
    """(x_mm, y_mm, theta_deg) of Table 1's box for a row (l^d, phi^d) by the rule above."""
    import math
    w = math.radians(WANDER_DEG_S)
    R = WANDER_MM_S / w
    th = w * TABLE_BOX_T_S
    lx, ly = R * math.sin(th), R - R * math.cos(th)       # the leader's ideal circle about (0, R)
    rx, ry = lx + ld * math.cos(math.radians(phid_deg) + th), ly + ld * math.sin(math.radians(phid_deg) + th)
    rr = math.hypot(rx, ry - R)                           # the follower's path: a circle of radius rr about the ICC
    away = 1.0 if rr > R else -1.0                        # outward if the follower is outside the leader's circle
    off = away * (P3DX_WIDTH_MM / 2 + TABLE_BOX_MM[1] / 2)
    return rx + off * rx / rr, ry + off * (ry - R) / rr, math.degrees(th) % 180.0


def check_box(path, ld, phid):
    """The scenario's box is where table_box() puts it (within 1 mm and 1 deg), else exit 2 naming the file."""
    import re
    m = re.search(r"box: \{x_mm: (-?[0-9.]+), y_mm: (-?[0-9.]+), size_mm: \[(\d+), (\d+)\], theta_deg: (-?[0-9.]+)",
                  open(path).read())
    want = table_box(ld, phid)
    if not m or abs(float(m.group(1)) - want[0]) > 1 or abs(float(m.group(2)) - want[1]) > 1 or \
            (int(m.group(3)), int(m.group(4))) != TABLE_BOX_MM or abs(float(m.group(5)) - want[2]) > 1:
        print("exp_001: %s: its box is not where the rule puts it: (%.0f, %.0f) mm, %.0f deg, %d x %d mm"
              % (path, want[0], want[1], want[2], TABLE_BOX_MM[0], TABLE_BOX_MM[1]), file=sys.stderr)
        sys.exit(2)


def scenario_path(name):
    return os.path.join(ROOT, "scenarios", name + ".yaml")


def variant(out, name, **subs):
    """A copy of scenarios/<name>.yaml in out with text replaced (subs: old=new pairs as a dict value),
    beside a link to the robot models it names."""
    models = os.path.join(out, "models")
    if not os.path.exists(models):
        os.symlink(os.path.join(ROOT, "scenarios", "models"), models)
    txt = open(scenario_path(name)).read()
    for old, new in subs["replace"]:
        if old not in txt:
            sys.exit("exp_001: %s has no '%s' to vary" % (scenario_path(name), old))
        txt = txt.replace(old, new)
    dst = os.path.join(out, "%s_%s.yaml" % (name, subs["tag"]))
    with open(dst, "w") as f:
        f.write(txt)
    return dst


def no_switch(out, name, tag="nosw", extra=()):
    """scenarios/<name>.yaml without its box and its role switching (the table's runs before issue 24)."""
    import re
    txt = open(scenario_path(name)).read()
    box = re.search(r"obstacles:\n  - box: .*\n", txt)
    if not box:
        sys.exit("exp_001: %s has no box to take out" % scenario_path(name))
    return variant(out, name, tag=tag, replace=[(box.group(0), ""), ("  role_switching: true\n", "")] + list(extra))


def arena_rows(out, scenarios, paper_rows=PAPER):
    """Table 1 rows run in the arena (in-process): [dict(p: paper row, pct: (%l, %phi, %theta), raw: (|dl|, |dphi|,
    theta_e), hash, run, thlf: theta_L - theta_F, err: lf_log.table_errors, sw: (requests, grants, releases),
    contacts)] over 30-120 s, before and after the switch; theta_e re-derived; %l = 100 |dl| / l^d,
    %phi = 100 |dphi| / phi^d (the row's, as the paper's columns), %theta = 100 theta_e / 360."""
    import lf_log
    from runlib import measured_run
    rows = []
    for p, path in zip(paper_rows, scenarios):
        run_dir, summary = measured_run(path, runs_dir=out)
        log = os.path.join(run_dir, "bus.lcmlog")
        h = lf_log.scenario_h_mm(path)
        e = lf_log.table_errors(log, 1, 2, p[2], p[3], h, 30.0)
        if e["all"]["n"] == 0:
            sys.exit("exp_001: %s: no SIM_TICK with robots 1 and 2 after 30 s" % log)
        a = e["all"]
        v = summary["validator"]
        rows.append({"p": p, "pct": (pct(a["dl"], p[2]), pct(a["dphi"], p[3]), pct(a["theta"], 360.0)),
                     "raw": (a["dl"], a["dphi"], a["theta"]), "hash": summary.get("truth_hash"), "run": run_dir,
                     "thlf": a["thlf"], "err": e, "sw": switch_times(log),
                     "contacts": v["robot_robot_contacts"] + v["robot_obstacle_contacts"] + v["robot_wall_contacts"]})
    return rows


def means(rows, key="pct"):
    """Table 1 means over every row given (the paper's mean line is over all seven)."""
    n = len(rows)
    return tuple(sum(r[key][i] for r in rows) / n for i in range(3))


def phase_pct(r, phase):
    e, p = r["err"][phase], r["p"]
    return pct(e["dl"], p[2]), pct(e["dphi"], p[3]), pct(e["theta"], 360.0)


TABLE_CONDITIONS = ("leader R1: SafeWander 160 mm/s, 4 deg/s (ICC 2.3 m) [paper]; follower R2: eq 3, k1 = k2 = 0.5515 "
                    "[paper], front point h = 114 mm (ours, by the robot's geometry, not fitted: the body's front edge, "
                    "a quarter of the P3-DX's 455 mm ahead of its axle); role switching on, errors before and after "
                    "the switch [paper: 'mean value before and after switching of roles']; the switch caused by one "
                    "200 x 180 mm box [paper's size] placed by a rule (ours, not fitted: beside the follower's ideal "
                    "path at the place it reaches at 75 s, on the side away from the leader, its near edge on the "
                    "follower's body edge); T_clear 2 s (ours); the leader's state on the radio at 5 Hz [paper], 5 % "
                    "lost, brought up to now by its age (ours); own odometry with 1 % wheel slip per tick (ours); "
                    "P3-DX on ODE; 120 s, statistics over 30-120 s of the truth (ours: the paper gives no durations)")
THETA_NOTE = ("theta_e re-derived (ours): the angle between the direction the reference point moves (eq 1) and the "
              "direction the follower's front point moves, so one definition serves every row; the paper's own "
              "theta_r = theta_L makes theta_L - theta_F geometric on a circle (20-30 deg for phi^d 135/157/202 in any "
              "rigid formation, against the paper's 1-2 deg), printed as 'thL-thF'; %theta = 100 theta_e / 360 "
              "(assumed: the paper does not give its formula); after the grant the follower is R1, at eq 4's "
              "phi^d + 180 deg; %phi divides by the row's phi^d either way (ours)")


def judge(m, label):
    """Missed bars of a seven-row mean line: each % below the paper's mean."""
    return ["Table 1 mean %%%s %.2f >= paper %.2f (%s)" % (name, ours, paper, label)
            for name, ours, paper in zip(("l", "phi", "theta"), m, PAPER_MEAN) if not ours < paper]


def arena_table(out, res):
    """Table 1 in the ODE arena beside the paper's, the seven-row mean line; the missed bars."""
    print("paper 001, Table 1 (S001-T1..T7) in the %s (in-process), scenarios/paper001_t<row>.yaml, seed = row."
          % ENGINE)
    print("conditions: " + (TABLE_CONDITIONS if ENGINE == "ODE arena" else
                            TABLE_CONDITIONS.replace("P3-DX on ODE", "P3-DX on the " + ENGINE)))
    print("* " + THETA_NOTE + "\n")
    paths = [scenario_path("paper001_%s" % p[0].lower()) for p in PAPER]
    for p, path in zip(PAPER, paths):
        check_box(path, p[2], p[3])
    rows = arena_rows(out, paths)
    t = res.table("Table 1: formation errors before and after the role switch (S001-T1..T7)", TABLE_CONDITIONS)
    print("  mean over 30-120 s, before the grant and after it (the paper's 'before and after switching of roles'):")
    print("  row  l^d phi^d |  |dl| mm    | |dphi| deg  | theta_e deg |     %l      |    %phi     |   %theta    | thL-thF")
    print("                 | ours paper  | ours paper  | ours paper  | ours paper  | ours paper  | ours paper  | ours")
    for r in rows:
        p, a, raw = r["p"], r["pct"], r["raw"]
        print("  %-4s %4d %4d  | %5.1f %4.0f  | %5.2f %4.2f  | %5.2f %4.1f  | %5.2f %4.2f  | %5.2f %4.2f  | %5.2f %4.2f  | %5.1f"
              % (p[0], p[2], p[3], raw[0], p[5], raw[1], p[6], raw[2], p[4], a[0], p[7], a[1], p[8], a[2], p[9],
                 r["thlf"]))
        cond = "l^d %d mm, phi^d %d deg (%s); one role switch" % (p[2], p[3], p[1])
        for name, i, j in (("|dl| mm", 0, 5), ("|dphi| deg", 1, 6)):
            t.row("%s %s" % (p[0], name), p[j], round(raw[i], 2), cond, "box placed by a rule (ours)",
                  results.at_most(raw[i], p[j]))
        t.row("%s theta_e deg" % p[0], p[4], round(raw[2], 2), cond, "theta_e re-derived (ours)",
              results.at_most(raw[2], p[4]))
        for name, i, j in (("%l", 0, 7), ("%phi", 1, 8), ("%theta", 2, 9)):
            t.row("%s %s" % (p[0], name), p[j], round(a[i], 2), cond,
                  "%theta = 100 theta_e / 360 (assumed)" if i == 2 else "", results.at_most(a[i], p[j]))
        t.row("%s theta_L - theta_F deg" % p[0], None, round(r["thlf"], 2), cond,
              "the paper's own definition (theta_r = theta_L); geometric on a circle", "not judged")
    m = means(rows)
    print("mean over T1-T7: l %.2f %% (paper %.2f %%)  phi %.2f %% (paper %.2f %%)  theta %.2f %% (paper %.2f %%;"
          " theta_e re-derived, ours)  [%s]" % (m[0], PAPER_MEAN[0], m[1], PAPER_MEAN[1], m[2], PAPER_MEAN[2],
                                               verdicts(m)))
    for name, i in (("%l", 0), ("%phi", 1), ("%theta", 2)):
        t.row("mean %s over T1-T7" % name, PAPER_MEAN[i], round(m[i], 2),
              "all seven rows, as the paper's mean line; before and after the switch",
              "theta_e re-derived (ours); %theta = 100 theta_e / 360 (assumed); box by a rule (ours)" if i == 2
              else "box by a rule (ours)", results.at_most(m[i], PAPER_MEAN[i]))
    missed = judge(m, "before and after the switch")
    print("  the switch in each row (R2 asks, R1 grants, R2 releases; t in s) and the same errors split at the grant:")
    print("  row  request grant release contacts | before: |dl| mm |dphi| deg theta_e deg | after: |dl| mm |dphi| deg"
          " theta_e deg")
    for r in rows:
        req, grant, rel = r["sw"]
        b, a = r["err"]["before"], r["err"]["after"]
        print("  %-4s %7s %5s %7s %8d | %15.1f %10.2f %11.2f | %14.1f %10.2f %11.2f"
              % (r["p"][0], fmt(req), fmt(grant), fmt(rel), r["contacts"], b["dl"], b["dphi"], b["theta"],
                 a["dl"], a["dphi"], a["theta"]))
        t.row("%s switch: request / grant / release s" % r["p"][0], "a switch ('before and after')",
              "%s / %s / %s" % (fmt(req), fmt(grant), fmt(rel)), "the box by the rule (ours)", "T_clear 2 s (ours)",
              "met" if len(grant) == 1 and len(rel) == 1 else "missed")
        t.row("%s contacts" % r["p"][0], 0, r["contacts"], "", "", "met" if r["contacts"] == 0 else "missed")
        if len(grant) != 1 or len(rel) != 1 or len(req) != 1:
            missed.append("Table 1 %s: %d requests, %d grants, %d releases (one switch expected)"
                          % (r["p"][0], len(req), len(grant), len(rel)))
        if r["contacts"]:
            missed.append("Table 1 %s: %d contacts" % (r["p"][0], r["contacts"]))
    for phase in ("before", "after"):
        mp = tuple(sum(phase_pct(r, phase)[i] for r in rows) / len(rows) for i in range(3))
        print("      %s the grant only: l %.2f %%  phi %.2f %%  theta %.2f %% (paper's mean over both: %.2f, %.2f,"
              " %.2f %%; not judged)" % (phase, mp[0], mp[1], mp[2], *PAPER_MEAN))
        for name, i in (("%l", 0), ("%phi", 1), ("%theta", 2)):
            t.row("mean %s over T1-T7, %s the grant only" % (name, phase), PAPER_MEAN[i], round(mp[i], 2),
                  "%s the switch" % phase, "one side of the paper's 'before and after' (ours)", "not judged")
    # the table's runs before issue 24: no box, no role switch (a labelled variant)
    nosw = arena_rows(out, [no_switch(out, "paper001_%s" % p[0].lower()) for p in PAPER])
    mn = means(nosw)
    print("      no box, no role switch (ours; the table's runs until issue 24, T1's truth hash %s): l %.2f %%  phi"
          " %.2f %%  theta %.2f %% (paper %.2f, %.2f, %.2f %%) [%s; not the paper's conditions]"
          % (nosw[0]["hash"], mn[0], mn[1], mn[2], *PAPER_MEAN, verdicts(mn)))
    for name, i in (("%l", 0), ("%phi", 1), ("%theta", 2)):
        t.row("mean %s over T1-T7, no box, no switch" % name, PAPER_MEAN[i], round(mn[i], 2),
              "no obstacle, no role switch", "not the paper's conditions (ours)",
              results.at_most(mn[i], PAPER_MEAN[i]) + " (not the paper's conditions)")
    # h = 50 mm was once fitted to the paper's theta_e of rows T1-T4: those rows are left out of this line
    h50 = arena_rows(out, [variant(out, "paper001_%s" % p[0].lower(), tag="h50", replace=[
        ("h_mm: 114", "h_mm: 50")]) for p in PAPER[4:]], PAPER[4:])
    m50 = means(h50)
    pm = tuple(sum(p[k] for p in PAPER[4:]) / 3.0 for k in (7, 8, 9))
    print("      h = 50 mm instead (fitted on T1-T4, so only T5-T7 here; with the switch): l %.2f %% (paper %.2f %%)"
          "  phi %.2f %% (paper %.2f %%)  theta %.2f %% (paper %.2f %%); %s"
          % (m50[0], pm[0], m50[1], pm[1], m50[2], pm[2], run_notes(h50)))
    for name, i in (("%l", 0), ("%phi", 1), ("%theta", 2)):
        t.row("mean %s over T5-T7, h = 50 mm" % name, round(pm[i], 2), round(m50[i], 2),
              "as above but h = 50 mm", "h fitted on T1-T4 (those rows left out)", results.at_most(m50[i], pm[i]))
    print("truth hashes: " + "  ".join("%s %s" % (r["p"][0], r["hash"]) for r in rows))
    for r in rows:
        res.hash("paper001_%s" % r["p"][0].lower(), r["hash"])
    from runlib import measured_run
    _, again = measured_run(scenario_path("paper001_t1"), runs_dir=out)
    same = again.get("truth_hash") == rows[0]["hash"]
    print("T1 again: truth hash %s (%s)" % (again.get("truth_hash"), "the same" if same else "DIFFERENT"))
    t.row("T1 run twice: truth hash", None, again.get("truth_hash"), "same seed", "",
          "same hash" if same else "DIFFERENT hash")
    if not same:
        missed.append("T1 twice: truth hashes %s and %s" % (rows[0]["hash"], again.get("truth_hash")))
    return missed


def run_notes(rows):
    """'k of n rows with one switch, c contacts': what a variant's runs did."""
    one = sum(1 for r in rows if len(r["sw"][0]) == 1 and len(r["sw"][1]) == 1 and len(r["sw"][2]) == 1)
    return "%d of %d rows with one switch, %d contacts" % (one, len(rows), sum(r["contacts"] for r in rows))


def verdicts(m):
    return ", ".join("%s %s" % (name, "held" if ours < paper else "MISSED")
                     for name, ours, paper in zip(("l", "phi", "theta"), m, PAPER_MEAN))


def switch_times(log):
    """Request, grant and release times of R2 (the follower of S001-E2) [s]."""
    import lf_log
    sw = lf_log.switches(log)
    pick = lambda kind, frm: [t for t, k, f, _ in sw if k == kind and f == frm]  # noqa: E731
    return pick(lf_log.REQUEST, 2), pick(lf_log.GRANT, 1), pick(lf_log.RELEASE, 2)


def dashes(settle):
    return ", ".join("-" if x is None else "%.1f" % x for x in settle)


def fmt(ts):
    return "/".join("%.1f" % t for t in ts) or "none"


E2_CONDITIONS = ("l^d 900 mm, phi^d 270 deg, start l 1019 mm, phi 258 deg [paper]; obstacles of the paper's sizes "
                 "placed (ours) so R2 meets them near 8.4 s and 26 s; h = 50 mm (ours); T_clear 2 s (ours); "
                 "ideal odometry, no radio loss (ours)")


def arena_switch(out, res, seeds):
    """S001-E2 in the arena: switch times beside the paper's, settling, then the noisy runs; missed bars."""
    import lf_log
    from runlib import measured_run
    missed = []
    print("\nrole switch (S001-E2) in the %s: scenarios/paper001_e2.yaml, l^d 900 mm, phi^d 270 deg, ideal" % ENGINE)
    print("odometry, no radio loss; run for %d s (the scenario's 40 s and 5 s more, so the last release has its"
          " 9 s to settle)" % E2_DURATION_S)
    print("the obstacles are placed (ours) so that R2 meets them near 8.4 s and 26 s: the request times match by")
    print("construction; left to compare: the release times (T_clear 2 s, ours), the settling (paper 9 s) and no")
    print("deadlock (one leader at a time, the team never without one)")
    t = res.table("Experiment 2: role switch (S001-E2)", E2_CONDITIONS)
    h_mm = lf_log.scenario_h_mm(scenario_path("paper001_e2"))
    run_dir, summary = measured_run(scenario_path("paper001_e2"), "--duration", str(E2_DURATION_S),
                                    runs_dir=out)
    log = os.path.join(run_dir, "bus.lcmlog")
    req, grant, rel = switch_times(log)
    print("request %s s  grant %s s (paper %s, obstacles placed for it)  release %s s (paper %s)"
          % (fmt(req), fmt(grant), fmt(PAPER_SWITCH[0]), fmt(rel), fmt(PAPER_SWITCH[1])))
    t.row("request / grant times s", fmt(PAPER_SWITCH[0]), "%s / %s" % (fmt(req), fmt(grant)), "ideal run",
          "obstacles placed (ours) for these times: equal by construction", "not judged (placed)")
    t.row("release times s", fmt(PAPER_SWITCH[1]), fmt(rel), "ideal run", "T_clear 2 s (ours)",
          "2 releases" if len(rel) == 2 else "%d releases (paper 2)" % len(rel))
    segs = lf_log.settling(log, 1, 2, 900, h_mm)
    settle = [x for _, _, x in segs]
    worst = None if None in settle else max(settle)
    print("settling: %s s (paper %.0f s)  [to 2 %% of l^d, after the start and each switch: %s s]"
          % ("never" if worst is None else "%.1f" % worst, PAPER_SETTLING_S,
             ", ".join("-" if x is None else "%.1f" % x for x in settle)))
    t.row("settling s (worst segment)", PAPER_SETTLING_S, None if worst is None else round(worst, 1),
          "ideal run", "to 2 % of l^d (assumed band)",
          "missed (never settles)" if worst is None else results.at_most(worst, PAPER_SETTLING_S))
    v = summary["validator"]
    most, none_s = lf_log.leaders(log)
    contacts = v["robot_robot_contacts"] + v["robot_obstacle_contacts"] + v["robot_wall_contacts"]
    print("contacts %d; at most %d leader at once, longest time without one %.1f s; truth hash %s"
          % (contacts, most, none_s, summary.get("truth_hash")))
    t.row("no deadlock: most leaders at once", "1 (no deadlock)", most, "ideal run", "",
          "met" if most == 1 else "missed")
    t.row("contacts", 0, contacts, "ideal run", "", "met" if contacts == 0 else "missed")
    res.hash("paper001_e2 (%d s)" % E2_DURATION_S, summary.get("truth_hash"))
    if worst is None or worst > PAPER_SETTLING_S:
        missed.append("E2 settling %s > 9 s" % settle)
    if len(grant) != 2 or len(rel) != 2:
        missed.append("E2: %d grants, %d releases (paper: 2 switches)" % (len(grant), len(rel)))
    plot_e2(log, os.path.join(out, "e2_path.png"), os.path.join(out, "e2_error.png"), segs, h_mm)
    res.figure("e2_path.png", "S001-E2 in the arena: paths (truth); obstacles placed (ours)")
    res.figure("e2_error.png", "S001-E2: separation error l - l^d, switches dashed, 2 % band dotted")
    print("the same with 1 %% wheel slip per tick and 5 %% radio loss (ours), seeds 1-%d:" % seeds)
    noisy = variant(out, "paper001_e2", tag="noisy", replace=[
        ("loss_probability: 0,", "loss_probability: 0.05,"), ("robot_model: p3dx\n", "robot_model: p3dx\nfaults: {slip_std: 0.01}\n")])
    settled = 0
    for seed in range(1, seeds + 1):
        run_dir, summary = measured_run(noisy, "--seed", str(seed), "--duration", str(E2_DURATION_S),
                                        runs_dir=out)
        log = os.path.join(run_dir, "bus.lcmlog")
        req, grant, rel = switch_times(log)
        settle = [x for _, _, x in lf_log.settling(log, 1, 2, 900, h_mm)]
        v = summary["validator"]
        contacts = v["robot_robot_contacts"] + v["robot_obstacle_contacts"] + v["robot_wall_contacts"]
        seen = [x for _, _, x in lf_log.settling(log, 1, 2, 900, h_mm, poses=lf_log.estimates)]
        print("  seed %d: request %s  grant %s  release %s s; settling %s s (in the robots' own estimates: %s s);"
              " contacts %d" % (seed, fmt(req), fmt(grant), fmt(rel), dashes(settle), dashes(seen), contacts))
        ok = None not in settle and max(settle) <= PAPER_SETTLING_S
        settled += ok
        if not ok:
            missed.append("E2 noisy seed %d: settling %s (- = still outside 2 %% at the segment's end)" % (seed, settle))
        if len(grant) != len(rel) or not grant or contacts:
            missed.append("E2 noisy seed %d: grants %s, releases %s, contacts %d" % (seed, grant, rel, contacts))
    t.row("settling <= 9 s, noisy seeds", "9 s", "%d of %d seeds" % (settled, seeds), "1 % slip, 5 % loss (ours)",
          "noise (ours)", "met" if settled == seeds else "missed in %d seeds" % (seeds - settled))
    return missed


def plot_e2(log, png_path, png_err, segs, h_mm):
    """Paths of S001-E2 (truth) with the obstacles, and the separation error with the switches marked."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import lf_log
    paths, t, err, pair = {}, [], [], (1, 2)
    events = [(tt, k, f, p) for tt, k, f, p in lf_log.switches(log) if k in (lf_log.GRANT, lf_log.RELEASE)]
    for tt, tr in lf_log.truth(log):
        for rid, r in tr.items():
            paths.setdefault(rid, ([], []))
            paths[rid][0].append(r.x_mm)
            paths[rid][1].append(r.y_mm)
        while events and tt >= events[0][0]:
            pair = (events[0][3], events[0][2])
            events.pop(0)
        t.append(tt)
        err.append(lf_log.separation_error(tr[pair[0]], tr[pair[1]], 900, h_mm))
    fig, ax = plt.subplots(figsize=(6, 6))
    for rid, (xs, ys) in sorted(paths.items()):
        ax.plot(xs, ys, label="R%d (truth)" % rid)
    for (cx, cy, w, h) in ((2600, -310, 550, 400), (1323, 3398, 200, 180)):
        ax.add_patch(plt.Rectangle((cx - w / 2, cy - h / 2), w, h, color="gray"))
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title("S001-E2 in the arena (ours)")
    ax.legend()
    fig.savefig(png_path, dpi=80)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(7, 3))
    ax.plot(t, err)
    for a, _, _ in segs[1:]:
        ax.axvline(a, color="red", ls="--", lw=0.8)
    ax.axhline(18, color="gray", ls=":")
    ax.axhline(-18, color="gray", ls=":")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("l - l^d [mm]")
    ax.set_title("S001-E2 (arena, ours): separation error; switches dashed, 2 % band dotted")
    fig.tight_layout()
    fig.savefig(png_err, dpi=80)
    plt.close(fig)


def arena_e1(out, res):
    """S001-E1 in the arena: the follower's errors while it follows, the switches, contacts; missed bars."""
    import lf_log
    from runlib import measured_run
    path = scenario_path("paper001_e1")
    run_dir, summary = measured_run(path, runs_dir=out)
    log = os.path.join(run_dir, "bus.lcmlog")
    dl, dphi, the, n = lf_log.follow_errors(log, 1, 2, 1000, 270, lf_log.scenario_h_mm(path))
    t = res.table("Experiment 1: wander among obstacles (S001-E1)", "1000 mm, 270 deg [paper], role switching, 90 s, "
                  "ideal odometry (ours); obstacle places (ours)")
    t.row("mean |dl| mm while R2 follows", None, round(dl, 1), "after 10 s", "paper: qualitative (Figs. 6-7)")
    t.row("theta_L - theta_F deg", None, round(the, 2), "after 10 s", "paper: qualitative")
    res.hash("paper001_e1", summary.get("truth_hash"))
    req, grant, rel = switch_times(log)
    v = summary["validator"]
    contacts = v["robot_robot_contacts"] + v["robot_obstacle_contacts"] + v["robot_wall_contacts"]
    print("\nwander among obstacles (S001-E1) in the %s: scenarios/paper001_e1.yaml, (1000 mm, 270 deg), role"
          " switching, 90 s, ideal odometry (paper: qualitative)" % ENGINE)
    print("while R2 follows R1, after 10 s: mean |dl| %.1f mm, |dphi| %.2f deg, theta_e %.2f deg; R2 asked at %s s,"
          " granted %s, released %s; contacts %d; truth hash %s"
          % (dl, dphi, the, fmt(req), fmt(grant), fmt(rel), contacts, summary.get("truth_hash")))
    t.row("contacts", 0, contacts, "", "", "met" if contacts == 0 else "missed")
    return ["E1: %d contacts" % contacts] if contacts else []


def kinematic_modes(out, res):
    """--kinematic only: Table 1's mean line without our state prediction (with the switch) and in the
    centralized mode (which the loader does not combine with role switching: no box, no switch there);
    on the kinematic engine they cost seconds; nothing judged: the paper has neither."""
    t = res.table("Table 1, other modes (S001-T1..T7, kinematic engine)", "as Table 1; predict: false (the law "
                  "on the state as heard, with the switch), or mode: centralized (the leader computes the follower's "
                  "command from its heard state and sends it: two radio hops; no box, no switch)")
    for tag, label, make in (
            ("plain", "without state prediction (predict: false), with the switch",
             lambda name: variant(out, name, tag="plain", replace=[("  predict: true\n", "  predict: false\n")])),
            ("cen", "centralized (mode: centralized), with prediction, no box, no switch (ours)",
             lambda name: no_switch(out, name, "cen", [("  predict: true\n", "  predict: true\n  mode: centralized\n")]))):
        rows = arena_rows(out, [make("paper001_%s" % p[0].lower()) for p in PAPER])
        m = means(rows)
        print("      %s: l %.2f %% (paper %.2f %%)  phi %.2f %% (paper %.2f %%)  theta %.2f %% (paper %.2f %%)"
              % (label, m[0], PAPER_MEAN[0], m[1], PAPER_MEAN[1], m[2], PAPER_MEAN[2]))
        for name, i in (("%l", 0), ("%phi", 1), ("%theta", 2)):
            t.row("mean %s over T1-T7, %s" % (name, label), PAPER_MEAN[i], round(m[i], 2), label, "ours",
                  "not judged")


def arena(out, quick, kinematic=False):
    res = results.Results("001", "Kuppan Chetty, Singaperumal & Nagarajan: leader-follower formation with role "
                          "switching (P3-DX)")
    res.note("Every robot runs its own firmware in the lockstep %s, in-process (tools/launch/run.py "
             "--in-process%s); measured from the truth in each run's log."
             % (ENGINE, " --kinematic: ideal unicycles" if kinematic else ""))
    missed = arena_table(out, res)
    if kinematic:
        kinematic_modes(out, res)
    missed += arena_switch(out, res, 2 if quick else 5)
    missed += arena_e1(out, res)
    res.write(out)
    from runlib import finish
    tag = "kin" if kinematic else "arena"
    return finish(out, missed, "001", [("e2_path.png", "paper001_%s_e2_path.png" % tag),
                                       ("e2_error.png", "paper001_%s_e2_error.png" % tag)])


def main():
    global ENGINE
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=None, help="run folder (default runs/<time>-exp-001)")
    ap.add_argument("--arena", action="store_true", help="the default: the lockstep ODE arena")
    ap.add_argument("--quick", action="store_true", help="fewer seeds (E2 with noise: 2 instead of 5)")
    ap.add_argument("--kinematic", action="store_true",
                    help="the same on the arena's kinematic engine (ideal unicycles), and Table 1 without "
                         "prediction and centralized")
    ap.add_argument("--bus", action="store_true", help="run the processes on LCM (tools/launch/run.py without --in-process; the same truth hashes, slower)")
    a = ap.parse_args()
    import runlib  # noqa: E402
    runlib.IN_PROCESS = not a.bus   # in one process (tools/launch/run.py --in-process) unless --bus
    runlib.KINEMATIC = a.kinematic  # on the arena's kinematic engine (tools/launch/run.py --kinematic)
    if a.kinematic:
        ENGINE = "arena's kinematic engine"
    out = a.out or os.path.join(ROOT, "runs", datetime.datetime.now().strftime("%Y%m%d-%H%M%S") + "-exp-001")
    os.makedirs(out, exist_ok=True)
    return arena(out, a.quick, a.kinematic)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Paper 001 experiments: Table 1 and the role switch, ours beside
the paper's (Kuppan Chetty, Singaperumal & Nagarajan).

    build/venv/bin/python tools/exp/exp_001.py [--out DIR]                 (make exp-001)
    build/venv/bin/python tools/exp/exp_001.py --kinematic [--loss P] [--noise F] [--out DIR]   (make exp-001 KIN=1)

By default in the lockstep ODE arena (in-process, tools/launch/run.py
--in-process), each robot running its own firmware in the leader-follower
mode (P3-DX model): Table 1 from the scenarios scenarios/paper001_t1..t7.yaml
(the leader's state heard on the arena's radio medium at 5 Hz with 5 % loss,
1 % wheel slip per tick, h = 114 mm by the robot's geometry), measured from
the truth in each run's log (SIM_TICK, read with tools/log/lcmlog.py) over
30-120 s, one line per row beside the paper's, the mean over all seven rows
(theta_e re-derived so one definition serves every row: lf_log.
track_heading_error; the paper's theta_L - theta_F printed beside it), rows
T5-T7 again with h = 50 mm (the value once fitted on T1-T4, so those rows are
left out), the truth hashes and T1 again (same seed, same hash); then the
role switch S001-E2 (scenarios/paper001_e2.yaml: request, grant, release
times beside the paper's, the settling of the separation after each switch,
tools/log/lf_log.py) and the same with noise over 5 seeds (--quick: 2).
The comparison as data in the run folder's results.json (tools/exp/
results.py, read by make report); plots of E2 into the run folder (into
docs/img too with DOCS_IMG=1).

--kinematic runs build/bin/sim-lf instead (the firmware laws in closed loop
on kinematic unicycles, firmware odometry with noise, 5 Hz radio with a
one-sample delay and loss) for S001-T1..T7 (seed = row number), the extra
in-line row (180 deg), S001-E2 and S001-E1, in the distributed mode with our
state prediction, without it, and centralized.

Exit 1 if a bar (docs/paper001_004.md) is missed (each miss is printed), 0
otherwise.
"""
import argparse
import datetime
import json
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path[:0] = [os.path.join(ROOT, "tools", d) for d in ("launch", "log", "bench")]
import results  # noqa: E402  (tools/exp, beside this file)
SIM = os.path.join(ROOT, "build", "bin", "sim-lf")
H_MM = 100.0   # front point (sim-lf, docs/paper001_004.md)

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


def sim(setup, *args, csv=None):
    cmd = [SIM, setup] + [str(a) for a in args]
    if csv:
        cmd += ["--csv", csv]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode == 2 or not p.stdout.strip():
        sys.exit("exp_001: %s failed (%d): %s" % (" ".join(cmd), p.returncode, p.stderr.strip()))
    return json.loads(p.stdout), p.returncode


def pct(x, ref):
    return 100.0 * x / ref


def table(mode, predict, noise, loss, extra=()):
    """Rows T1..T7 (+ the in-line row); returns the list of result dicts."""
    out = []
    for i, row in enumerate(PAPER + [("T180", "in-line", 1000, 180, None, None, None, None, None, None)]):
        args = ["--seed", i + 1, "--noise", noise, "--loss", loss, "--mode", mode] + list(extra)
        if predict:
            args.append("--predict")
        r, _ = sim(row[0].lower(), *args)
        out.append(r)
    return out


def print_table(title, rows):
    print(title)
    print("  row  topology     l^d phi^d |   |dl| mm     |dphi| deg        %l          %phi        %theta"
          "     theta_e deg")
    print("                              |  ours paper   ours paper   ours paper   ours paper   ours paper"
          "   ours paper")
    sums = [0.0, 0.0, 0.0]
    for r, p in zip(rows, PAPER + [None]):
        ld, phid = r["ld_mm"], r["phid_deg"]
        pl, pp, pt = pct(r["dl_mm"], ld), pct(r["dphi_deg"], phid), pct(r["theta_e_deg"], 360.0)
        geometric = phid not in (270,)
        mark = "*" if geometric else " "
        if p is None:
            print("  %-4s %-10s %5.0f %5.0f | %5.1f   --   %5.2f   --   %5.2f   --   %5.2f   --   %5.2f%s  --"
                  "   %5.2f%s  --   (extra: in-line, named in the text)"
                  % ("T180", "in-line", ld, phid, r["dl_mm"], r["dphi_deg"], pl, pp, pt, mark,
                     r["theta_e_deg"], mark))
            continue
        print("  %-4s %-10s %5.0f %5.0f | %5.1f %5.0f   %5.2f %5.2f  %5.2f %5.2f  %5.2f %5.2f  %5.2f%s %5.2f"
              "  %5.2f%s %5.1f"
              % (p[0], p[1], ld, phid, r["dl_mm"], p[5], r["dphi_deg"], p[6], pl, p[7], pp, p[8],
                 pt, mark, p[9], r["theta_e_deg"], mark, p[4]))
        sums[0] += pl
        sums[1] += pp
    n = len(PAPER)
    mean_t = sum(pct(r["theta_e_deg"], 360.0) for r in rows[:n]) / n   # all seven rows, as the paper's mean line
    means = (sums[0] / n, sums[1] / n, mean_t)
    print("  mean: l %.2f %% (paper %.2f %%)  phi %.2f %% (paper %.2f %%)  theta %.2f %% (paper %.2f %%)"
          % (means[0], PAPER_MEAN[0], means[1], PAPER_MEAN[1], means[2], PAPER_MEAN[2]))
    return means


def plot_run(csv, png_path, png_err, boxes, ld, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = [list(map(float, l.split(","))) for l in open(csv)]
    n = (len(rows[0]) - 1) // 3
    fig, ax = plt.subplots(figsize=(6, 6))
    for i in range(n):
        ax.plot([r[1 + 3 * i] for r in rows], [r[2 + 3 * i] for r in rows], label="R%d (truth)" % (i + 1))
    for (cx, cy, hx, hy) in boxes:
        ax.add_patch(plt.Rectangle((cx - hx, cy - hy), 2 * hx, 2 * hy, color="gray"))
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title(title)
    ax.legend()
    fig.savefig(png_path, dpi=80)
    plt.close(fig)
    # separation of R2's front point from R1's axle (the measured pair of the formation)
    t, dl = [], []
    for r in rows:
        x1, y1, x2, y2, th2 = r[1], r[2], r[4], r[5], r[6]
        t.append(r[0])
        dl.append(math.hypot(x2 + H_MM * math.cos(th2) - x1, y2 + H_MM * math.sin(th2) - y1) - ld)
    fig, ax = plt.subplots(figsize=(7, 3))
    ax.plot(t, dl)
    ax.axhline(0.02 * ld, color="gray", ls=":")
    ax.axhline(-0.02 * ld, color="gray", ls=":")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("l - l^d [mm] (R2 front from R1 axle)")
    ax.set_title(title + ": separation error, 2 % band dotted")
    fig.tight_layout()
    fig.savefig(png_err, dpi=80)
    plt.close(fig)


def arena_stats(log, ld, phid, h_mm, t0_s=30.0):
    """Mean |l - l^d| [mm], |phi - phi^d| [deg], |theta_e| [deg] of R2's true
    front point (h_mm ahead of its axle) against R1's true axle centre and heading, over
    t >= t0_s, from the SIM_TICK truth of a run's log (lf_log.follow_errors)."""
    import lf_log
    dl, dphi, the, n = lf_log.follow_errors(log, 1, 2, ld, phid, h_mm, t0_s)
    if n == 0:
        sys.exit("exp_001: %s: no SIM_TICK with robots 1 and 2 after %g s" % (log, t0_s))
    return dl, dphi, the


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


def arena_rows(out, scenarios, paper_rows=PAPER):
    """Table 1 rows run in the arena (in-process): [(paper row, (%l, %phi, %theta), (|dl|, |dphi|, theta_e),
    hash, run, theta_L - theta_F)], theta_e re-derived (lf_log.track_heading_error), %theta = 100 theta_e / 360."""
    import lf_log
    from runlib import measured_run
    rows = []
    for p, path in zip(paper_rows, scenarios):
        run_dir, summary = measured_run(path, "--in-process", runs_dir=out)
        log = os.path.join(run_dir, "bus.lcmlog")
        h = lf_log.scenario_h_mm(path)
        dl, dphi, the_lf = arena_stats(log, p[2], p[3], h)
        the, _ = lf_log.track_heading_error(log, 1, 2, p[2], p[3], h, 30.0)
        rows.append((p, (pct(dl, p[2]), pct(dphi, p[3]), pct(the, 360.0)), (dl, dphi, the),
                     summary.get("truth_hash"), run_dir, the_lf))
    return rows


def means(rows):
    """Table 1 means over every row given (the paper's mean line is over all seven)."""
    n = len(rows)
    return tuple(sum(r[1][i] for r in rows) / n for i in range(3))


TABLE_CONDITIONS = ("leader R1: SafeWander 160 mm/s, 4 deg/s (ICC 2.3 m) [paper]; follower R2: eq 3, k1 = k2 = 0.5515 "
                    "[paper], front point h = 114 mm (ours, by the robot's geometry, not fitted: the body's front edge, a quarter of the P3-DX's 455 mm ahead of its axle); the leader's "
                    "state on the radio at 5 Hz [paper], 5 % lost, brought up to now by its age (ours); own odometry "
                    "with 1 % wheel slip per tick (ours); P3-DX on ODE; 120 s, statistics over 30-120 s of the truth "
                    "(ours); no obstacles and no role switch (ours: the paper's table is 'before and after switching "
                    "of roles' and does not say what triggered its switches)")
THETA_NOTE = ("theta_e re-derived (ours): the angle between the direction the reference point moves (eq 1) and the "
              "direction the follower's front point moves, so one definition serves every row; the paper's own "
              "theta_r = theta_L makes theta_L - theta_F geometric on a circle (20-30 deg for phi^d 135/157/202 in any "
              "rigid formation, against the paper's 1-2 deg), printed as 'thL-thF'; %theta = 100 theta_e / 360 "
              "(assumed: the paper does not give its formula)")


def arena_table(out, res):
    """Table 1 in the ODE arena beside the paper's, the seven-row mean line; the missed bars."""
    print("paper 001, Table 1 (S001-T1..T7) in the ODE arena (in-process), scenarios/paper001_t<row>.yaml, seed = row.")
    print("conditions: " + TABLE_CONDITIONS)
    print("* " + THETA_NOTE + "\n")
    rows = arena_rows(out, [scenario_path("paper001_%s" % p[0].lower()) for p in PAPER])
    t = res.table("Table 1: formation errors (S001-T1..T7)", TABLE_CONDITIONS)
    print("  row  l^d phi^d |  |dl| mm    | |dphi| deg  | theta_e deg |     %l      |    %phi     |   %theta    | thL-thF")
    print("                 | ours paper  | ours paper  | ours paper  | ours paper  | ours paper  | ours paper  | ours")
    for p, a, raw, _, _, the_lf in rows:
        print("  %-4s %4d %4d  | %5.1f %4.0f  | %5.2f %4.2f  | %5.2f %4.1f  | %5.2f %4.2f  | %5.2f %4.2f  | %5.2f %4.2f  | %5.1f"
              % (p[0], p[2], p[3], raw[0], p[5], raw[1], p[6], raw[2], p[4], a[0], p[7], a[1], p[8], a[2], p[9],
                 the_lf))
        cond = "l^d %d mm, phi^d %d deg (%s)" % (p[2], p[3], p[1])
        for name, i, j, unit in (("|dl| mm", 0, 5, ""), ("|dphi| deg", 1, 6, "")):
            t.row("%s %s" % (p[0], name), p[j], round(raw[i], 2), cond, "", results.at_most(raw[i], p[j]))
        t.row("%s theta_e deg" % p[0], p[4], round(raw[2], 2), cond, "theta_e re-derived (ours)",
              results.at_most(raw[2], p[4]))
        t.row("%s theta_L - theta_F deg" % p[0], None, round(the_lf, 2), cond,
              "the paper's own definition (theta_r = theta_L); geometric on a circle", "not judged")
    m = means(rows)
    print("mean over T1-T7: l %.2f %% (paper %.2f %%)  phi %.2f %% (paper %.2f %%)  theta %.2f %% (paper %.2f %%;"
          " theta_e re-derived, ours)" % (m[0], PAPER_MEAN[0], m[1], PAPER_MEAN[1], m[2], PAPER_MEAN[2]))
    for name, i in (("%l", 0), ("%phi", 1), ("%theta", 2)):
        t.row("mean %s over T1-T7" % name, PAPER_MEAN[i], round(m[i], 2), "all seven rows, as the paper's mean line",
              "theta_e re-derived (ours); %theta = 100 theta_e / 360 (assumed)" if i == 2 else "",
              results.at_most(m[i], PAPER_MEAN[i]))
    missed = ["Table 1 mean %%%s %.2f >= paper %.2f" % (name, ours, paper)
              for name, ours, paper in zip(("l", "phi", "theta"), m, PAPER_MEAN) if not ours < paper]
    # h = 50 mm was once fitted to the paper's theta_e of rows T1-T4: those rows are left out of this line
    h50 = arena_rows(out, [variant(out, "paper001_%s" % p[0].lower(), tag="h50", replace=[
        ("h_mm: 114", "h_mm: 50")]) for p in PAPER[4:]], PAPER[4:])
    m50 = means(h50)
    pm = tuple(sum(p[k] for p in PAPER[4:]) / 3.0 for k in (7, 8, 9))
    print("      h = 50 mm instead (fitted on T1-T4, so only T5-T7 here): l %.2f %% (paper %.2f %%)  phi %.2f %%"
          " (paper %.2f %%)  theta %.2f %% (paper %.2f %%)" % (m50[0], pm[0], m50[1], pm[1], m50[2], pm[2]))
    for name, i in (("%l", 0), ("%phi", 1), ("%theta", 2)):
        t.row("mean %s over T5-T7, h = 50 mm" % name, round(pm[i], 2), round(m50[i], 2),
              "as above but h = 50 mm", "h fitted on T1-T4 (those rows left out)", results.at_most(m50[i], pm[i]))
    print("truth hashes: " + "  ".join("%s %s" % (r[0][0], r[3]) for r in rows))
    for r in rows:
        res.hash("paper001_%s" % r[0][0].lower(), r[3])
    from runlib import measured_run
    _, again = measured_run(scenario_path("paper001_t1"), "--in-process", runs_dir=out)
    same = again.get("truth_hash") == rows[0][3]
    print("T1 again: truth hash %s (%s)" % (again.get("truth_hash"), "the same" if same else "DIFFERENT"))
    t.row("T1 run twice: truth hash", None, again.get("truth_hash"), "same seed", "",
          "same hash" if same else "DIFFERENT hash")
    if not same:
        missed.append("T1 twice: truth hashes %s and %s" % (rows[0][3], again.get("truth_hash")))
    return missed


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
    print("\nrole switch (S001-E2) in the arena: scenarios/paper001_e2.yaml, l^d 900 mm, phi^d 270 deg, ideal")
    print("odometry, no radio loss; run for %d s (the scenario's 40 s and 5 s more, so the last release has its"
          " 9 s to settle)" % E2_DURATION_S)
    print("the obstacles are placed (ours) so that R2 meets them near 8.4 s and 26 s: the request times match by")
    print("construction; left to compare: the release times (T_clear 2 s, ours), the settling (paper 9 s) and no")
    print("deadlock (one leader at a time, the team never without one)")
    t = res.table("Experiment 2: role switch (S001-E2)", E2_CONDITIONS)
    h_mm = lf_log.scenario_h_mm(scenario_path("paper001_e2"))
    run_dir, summary = measured_run(scenario_path("paper001_e2"), "--duration", str(E2_DURATION_S), "--in-process",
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
        run_dir, summary = measured_run(noisy, "--seed", str(seed), "--duration", str(E2_DURATION_S), "--in-process",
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
    run_dir, summary = measured_run(path, "--in-process", runs_dir=out)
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
    print("\nwander among obstacles (S001-E1) in the arena: scenarios/paper001_e1.yaml, (1000 mm, 270 deg), role"
          " switching, 90 s, ideal odometry (paper: qualitative)")
    print("while R2 follows R1, after 10 s: mean |dl| %.1f mm, |dphi| %.2f deg, theta_e %.2f deg; R2 asked at %s s,"
          " granted %s, released %s; contacts %d; truth hash %s"
          % (dl, dphi, the, fmt(req), fmt(grant), fmt(rel), contacts, summary.get("truth_hash")))
    t.row("contacts", 0, contacts, "", "", "met" if contacts == 0 else "missed")
    return ["E1: %d contacts" % contacts] if contacts else []


def arena(out, quick):
    res = results.Results("001", "Kuppan Chetty, Singaperumal & Nagarajan: leader-follower formation with role "
                          "switching (P3-DX)")
    res.note("Every robot runs its own firmware in the lockstep ODE arena, in-process (tools/launch/run.py "
             "--in-process); measured from the truth in each run's log.")
    missed = arena_table(out, res)
    missed += arena_switch(out, res, 2 if quick else 5)
    missed += arena_e1(out, res)
    res.write(out)
    from runlib import finish
    return finish(out, missed, "001", [("e2_path.png", "paper001_arena_e2_path.png"),
                                       ("e2_error.png", "paper001_arena_e2_error.png")])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--noise", type=float, default=0.01, help="odometry noise (sim-lf --noise), default 0.01")
    ap.add_argument("--loss", type=float, default=0.05, help="radio loss per receiver, default 0.05")
    ap.add_argument("--out", default=None, help="run folder (default runs/<time>-exp-001)")
    ap.add_argument("--arena", action="store_true", help="the default: the lockstep ODE arena")
    ap.add_argument("--quick", action="store_true", help="fewer seeds (E2 with noise: 2 instead of 5)")
    ap.add_argument("--kinematic", action="store_true",
                    help="sim-lf instead (kinematic unicycles): Table 1 in both modes, E1, E2")
    ap.add_argument("--bus", action="store_true", help="run the processes on LCM (tools/launch/run.py without --in-process; the same truth hashes, slower)")
    a = ap.parse_args()
    import runlib  # noqa: E402
    runlib.IN_PROCESS = not a.bus   # in one process (tools/launch/run.py --in-process) unless --bus
    if not os.access(SIM, os.X_OK):
        sys.exit("exp_001: %s missing: run make build" % SIM)
    out = a.out or os.path.join(ROOT, "runs", datetime.datetime.now().strftime("%Y%m%d-%H%M%S") + "-exp-001")
    os.makedirs(out, exist_ok=True)
    missed = []
    if not a.kinematic:
        return arena(out, a.quick)

    print("paper 001, Table 1 (S001-T1..T7): leader on its 2292 mm circle, 120 s, statistics over 30-120 s")
    print("ours: sim-lf, kinematic unicycles, firmware odometry (noise %g), 5 Hz radio, one-sample delay,"
          " loss %g; seed = row number" % (a.noise, a.loss))
    print("%l = 100 |dl| / l^d, %phi = 100 |dphi| / phi^d (the table's convention); %theta = 100 theta_e / 360"
          " (ours: the paper's formula is not recoverable)")
    print("* theta_e here is theta_L - theta_F, geometric on this circle for phi^d != 270 (atan(h/R) = 4.4 deg at 90;"
          " 20-29 deg collateral), so the theta mean over all seven rows is no like-for-like comparison (the arena's"
          " table re-derives theta_e)\n")
    main_rows = table("distributed", True, a.noise, a.loss)
    m = print_table("distributed, with state prediction (ours; the main line):", main_rows)
    for name, ours, paper in zip(("l", "phi", "theta"), m, PAPER_MEAN):
        if not ours < paper:
            missed.append("Table 1 mean %%%s %.2f >= paper %.2f (distributed, prediction)" % (name, ours, paper))
    print()
    plain = table("distributed", False, a.noise, a.loss)
    print_table("distributed, the paper's law as printed (state used as heard, no prediction):", plain)
    print()
    small_h = table("distributed", True, a.noise, a.loss, ("--h", 50))
    print_table("distributed, with prediction, h = 50 mm (ours: the paper gives no h; a smaller h shrinks the"
                " geometric theta_e, atan(h/R)):", small_h)
    print()
    cen = table("centralized", True, a.noise, a.loss)
    print_table("centralized (a PC computes the follower's command; two radio hops), with prediction:", cen)

    print("\nrole switch (S001-E2): l^d 900 mm, phi^d 270 deg; obstacles placed (ours) so R2 meets them near"
          " 8.4 s and 26 s")
    boxes_e2 = [(2755, -218, 275, 200), (2000, 3415, 100, 90)]
    for mode in ("distributed", "centralized"):
        csv = os.path.join(out, "e2_%s.csv" % mode)
        r, rc = sim("e2", "--predict", "--mode", mode, "--noise", a.noise, "--loss", a.loss, csv=csv)
        with open(os.path.join(out, "e2_%s.json" % mode), "w") as f:
            json.dump(r, f)
        print("  %-11s request %-12s grant %-12s release %-12s (paper: request/grant %s, release %s)"
              % (mode, r["request_s"], r["grant_s"], r["release_s"], PAPER_SWITCH[0], PAPER_SWITCH[1]))
        worst = max(r["settling_s"]) if r["settling_s"] else float("nan")
        print("  %-11s settling: %.1f s (paper %.0f s); per segment (start, after each switch): %s s;"
              " contacts %d, min distance to an obstacle %.0f mm, truth hash %s"
              % (mode, worst, PAPER_SETTLING_S, r["settling_s"], r["contacts"], r["min_obstacle_mm"],
                 r["truth_hash"]))
        if rc != 0 or len(r["grant_s"]) != len(r["release_s"]) or not r["grant_s"]:
            missed.append("E2 %s: a role switch did not complete (grants %s, releases %s)"
                          % (mode, r["grant_s"], r["release_s"]))
        if worst > PAPER_SETTLING_S:
            missed.append("E2 %s: settling %.1f s > 9 s" % (mode, worst))
        if len(r["grant_s"]) < 2:
            missed.append("E2 %s: %d switch(es), the paper has 2" % (mode, len(r["grant_s"])))
        if mode == "distributed":
            plot_run(csv, os.path.join(out, "e2_path.png"), os.path.join(out, "e2_error.png"), boxes_e2, 900,
                     "S001-E2 (ours, sim-lf)")

    csv = os.path.join(out, "e1.csv")
    r, rc = sim("e1", "--predict", "--noise", a.noise, "--loss", a.loss, csv=csv)
    print("\nwander among obstacles (S001-E1, paper: qualitative): mean |dl| %.1f mm, |dphi| %.2f deg,"
          " theta_e %.2f deg after 10 s; contacts %d, min distance to an obstacle %.0f mm"
          % (r["dl_mm"], r["dphi_deg"], r["theta_e_deg"], r["contacts"], r["min_obstacle_mm"]))
    if r["contacts"]:
        missed.append("E1: %d contacts" % r["contacts"])
    plot_run(csv, os.path.join(out, "e1_path.png"), os.path.join(out, "e1_error.png"),
             [(2257, 1894, 275, 200), (-1473, 4048, 100, 90)], 1000, "S001-E1 (ours, sim-lf)")
    from runlib import finish
    return finish(out, missed, "001", [(f, "paper001_" + f) for f in ("e1_path.png", "e2_path.png", "e2_error.png")])


if __name__ == "__main__":
    sys.exit(main())

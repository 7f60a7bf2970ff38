#!/usr/bin/env python3
"""Paper 001 experiments: Table 1 and the role switch, ours beside
the paper's (Kuppan Chetty, Singaperumal & Nagarajan).

    build/venv/bin/python tools/exp/exp_001.py [--out DIR]                 (make exp-001)
    build/venv/bin/python tools/exp/exp_001.py --kinematic [--loss P] [--noise F] [--out DIR]   (make exp-001 KIN=1)

By default in the lockstep ODE arena, each robot running its own firmware
in the leader-follower mode (P3-DX model): Table 1 from the scenarios
scenarios/paper001_t1..t7.yaml (the leader's state heard on the arena's
radio medium at 5 Hz with 5 % loss, 1 % wheel slip per tick), measured from
the truth in each run's log (SIM_TICK, read with tools/log/lcmlog.py) over
30-120 s, one line per row beside the paper's, the mean line, rows T1-T4
again with h = 100 mm, the truth hashes and T1 again (same seed, same
hash); then the role switch S001-E2 (scenarios/paper001_e2.yaml: request,
grant, release times beside the paper's, the settling of the separation
after each switch, tools/log/lf_log.py) and the same with noise over 5 seeds.
Plots of E2's paths and separation error into the run folder and docs/img.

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
    theta_rows = rows[:4]
    mean_t = sum(pct(r["theta_e_deg"], 360.0) for r in theta_rows) / 4.0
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


def arena_rows(out, scenarios):
    """Table 1 rows run in the arena: [(paper row, (%l, %phi, %theta), (|dl|, |dphi|, theta_e), hash, run)]."""
    import lf_log
    from runlib import measured_run
    rows = []
    for p, path in zip(PAPER, scenarios):
        run_dir, summary = measured_run(path, runs_dir=out)
        dl, dphi, the = arena_stats(os.path.join(run_dir, "bus.lcmlog"), p[2], p[3], lf_log.scenario_h_mm(path))
        rows.append((p, (pct(dl, p[2]), pct(dphi, p[3]), pct(the, 360.0)), (dl, dphi, the),
                     summary.get("truth_hash"), run_dir))
    return rows


def means(rows):
    """Table 1 means: %l and %phi over T1-T7, %theta over T1-T4 (T5-T7's theta_e is geometric)."""
    n = len(rows)
    return (sum(r[1][0] for r in rows) / n, sum(r[1][1] for r in rows) / n, sum(r[1][2] for r in rows[:4]) / 4.0)


def arena_table(out):
    """Table 1 in the ODE arena beside the paper's, the mean line, the same with h = 100 mm; the missed bars."""
    print("paper 001, Table 1 (S001-T1..T7) in the lockstep ODE arena: scenarios/paper001_t<row>.yaml, P3-DX,")
    print("each robot's own firmware (leader: SafeWander 160 mm/s, 4 deg/s; follower: eq 3, k = 0.5515 1/s, h = 50 mm,")
    print("on the leader's radio state, 5 Hz, 5 % lost, brought up to now by its age; own odometry, 1 % wheel slip")
    print("per tick); 120 s, statistics over 30-120 s from the truth in the log; seed = row number. All ours but the")
    print("paper columns. %l = 100 |dl| / l^d, %phi = 100 |dphi| / phi^d, %theta = 100 theta_e / 360 (ours).")
    print("* theta_e is geometric on this circle for phi^d != 270 (atan(h / R_F)); T5-T7 stay out of the theta mean\n")
    rows = arena_rows(out, [scenario_path("paper001_%s" % p[0].lower()) for p in PAPER])
    print("  row  l^d phi^d |  |dl| mm    | |dphi| deg  |     %l      |    %phi     |   %theta")
    print("                 | ours paper  | ours paper  | ours paper  | ours paper  | ours  paper")
    for p, a, raw, _, _ in rows:
        mark = " " if p[0] in ("T1", "T2", "T3", "T4") else "*"
        print("  %-4s %4d %4d  | %5.1f %4.0f  | %5.2f %4.2f  | %5.2f %4.2f  | %5.2f %4.2f  | %5.2f%s %4.2f"
              % (p[0], p[2], p[3], raw[0], p[5], raw[1], p[6], a[0], p[7], a[1], p[8], a[2], mark, p[9]))
    m = means(rows)
    print("mean: l %.2f %% (paper %.2f %%)  phi %.2f %% (paper %.2f %%)  theta %.2f %% (paper %.2f %%)"
          % (m[0], PAPER_MEAN[0], m[1], PAPER_MEAN[1], m[2], PAPER_MEAN[2]))
    missed = ["Table 1 mean %%%s %.2f >= paper %.2f" % (name, ours, paper)
              for name, ours, paper in zip(("l", "phi", "theta"), m, PAPER_MEAN) if not ours < paper]
    # the same rows T1-T4 with h = 100 mm (the value fitted to rows 1-2 alone): theta_e grows as atan(h / R_F)
    h100 = arena_rows(out, [variant(out, "paper001_%s" % p[0].lower(), tag="h100", replace=[
        ("h_mm: 50", "h_mm: 100")]) for p in PAPER[:4]])
    print("      h = 100 mm instead (rows T1-T4, ours): theta %.2f %%  (T1 %.2f, T2 %.2f, T3 %.2f, T4 %.2f %%)"
          % ((sum(r[1][2] for r in h100) / 4.0,) + tuple(r[1][2] for r in h100)))
    print("truth hashes: " + "  ".join("%s %s" % (r[0][0], r[3]) for r in rows))
    from runlib import measured_run
    _, again = measured_run(scenario_path("paper001_t1"), runs_dir=out)
    same = again.get("truth_hash") == rows[0][3]
    print("T1 again: truth hash %s (%s)" % (again.get("truth_hash"), "the same" if same else "DIFFERENT"))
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


def arena_switch(out):
    """S001-E2 in the arena: switch times beside the paper's, settling, then the noisy runs; missed bars."""
    import lf_log
    from runlib import measured_run
    missed = []
    print("\nrole switch (S001-E2) in the arena: scenarios/paper001_e2.yaml, l^d 900 mm, phi^d 270 deg, ideal")
    print("odometry, no radio loss; obstacles placed (ours) so R2 meets them near 8.4 s and 26 s; run for %d s"
          % E2_DURATION_S)
    print("(the scenario's 40 s and 5 s more, so the last release has its 9 s to settle)")
    h_mm = lf_log.scenario_h_mm(scenario_path("paper001_e2"))
    run_dir, summary = measured_run(scenario_path("paper001_e2"), "--duration", str(E2_DURATION_S), runs_dir=out)
    log = os.path.join(run_dir, "bus.lcmlog")
    req, grant, rel = switch_times(log)
    print("request %s s  grant %s s (paper %s)  release %s s (paper %s)"
          % (fmt(req), fmt(grant), fmt(PAPER_SWITCH[0]), fmt(rel), fmt(PAPER_SWITCH[1])))
    segs = lf_log.settling(log, 1, 2, 900, h_mm)
    settle = [x for _, _, x in segs]
    worst = None if None in settle else max(settle)
    print("settling: %s s (paper %.0f s)  [to 2 %% of l^d, after the start and each switch: %s s]"
          % ("never" if worst is None else "%.1f" % worst, PAPER_SETTLING_S,
             ", ".join("-" if x is None else "%.1f" % x for x in settle)))
    v = summary["validator"]
    most, none_s = lf_log.leaders(log)
    print("contacts %d; at most %d leader at once; truth hash %s"
          % (v["robot_robot_contacts"] + v["robot_obstacle_contacts"] + v["robot_wall_contacts"], most,
             summary.get("truth_hash")))
    if worst is None or worst > PAPER_SETTLING_S:
        missed.append("E2 settling %s > 9 s" % settle)
    if len(grant) != 2 or len(rel) != 2:
        missed.append("E2: %d grants, %d releases (paper: 2 switches)" % (len(grant), len(rel)))
    plot_e2(log, os.path.join(out, "e2_path.png"), os.path.join(out, "e2_error.png"), segs, h_mm)
    print("the same with 1 % wheel slip per tick and 5 % radio loss (ours), seeds 1-5:")
    noisy = variant(out, "paper001_e2", tag="noisy", replace=[
        ("loss_probability: 0,", "loss_probability: 0.05,"), ("robot_model: p3dx\n", "robot_model: p3dx\nfaults: {slip_std: 0.01}\n")])
    for seed in range(1, 6):
        run_dir, summary = measured_run(noisy, "--seed", str(seed), "--duration", str(E2_DURATION_S), runs_dir=out)
        log = os.path.join(run_dir, "bus.lcmlog")
        req, grant, rel = switch_times(log)
        settle = [x for _, _, x in lf_log.settling(log, 1, 2, 900, h_mm)]
        v = summary["validator"]
        contacts = v["robot_robot_contacts"] + v["robot_obstacle_contacts"] + v["robot_wall_contacts"]
        seen = [x for _, _, x in lf_log.settling(log, 1, 2, 900, h_mm, poses=lf_log.estimates)]
        print("  seed %d: request %s  grant %s  release %s s; settling %s s (in the robots' own estimates: %s s);"
              " contacts %d" % (seed, fmt(req), fmt(grant), fmt(rel), dashes(settle), dashes(seen), contacts))
        if None in settle or max(settle) > PAPER_SETTLING_S:
            missed.append("E2 noisy seed %d: settling %s (- = still outside 2 %% at the segment's end)" % (seed, settle))
        if len(grant) != len(rel) or not grant or contacts:
            missed.append("E2 noisy seed %d: grants %s, releases %s, contacts %d" % (seed, grant, rel, contacts))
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


def arena_e1(out):
    """S001-E1 in the arena: the follower's errors while it follows, the switches, contacts; missed bars."""
    import lf_log
    from runlib import measured_run
    path = scenario_path("paper001_e1")
    run_dir, summary = measured_run(path, runs_dir=out)
    log = os.path.join(run_dir, "bus.lcmlog")
    dl, dphi, the, n = lf_log.follow_errors(log, 1, 2, 1000, 270, lf_log.scenario_h_mm(path))
    req, grant, rel = switch_times(log)
    v = summary["validator"]
    contacts = v["robot_robot_contacts"] + v["robot_obstacle_contacts"] + v["robot_wall_contacts"]
    print("\nwander among obstacles (S001-E1) in the arena: scenarios/paper001_e1.yaml, (1000 mm, 270 deg), role"
          " switching, 90 s, ideal odometry (paper: qualitative)")
    print("while R2 follows R1, after 10 s: mean |dl| %.1f mm, |dphi| %.2f deg, theta_e %.2f deg; R2 asked at %s s,"
          " granted %s, released %s; contacts %d; truth hash %s"
          % (dl, dphi, the, fmt(req), fmt(grant), fmt(rel), contacts, summary.get("truth_hash")))
    return ["E1: %d contacts" % contacts] if contacts else []


def arena(out):
    missed = arena_table(out)
    missed += arena_switch(out)
    missed += arena_e1(out)
    from runlib import finish
    return finish(out, missed, "001", [("e2_path.png", "paper001_arena_e2_path.png"),
                                       ("e2_error.png", "paper001_arena_e2_error.png")])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--noise", type=float, default=0.01, help="odometry noise (sim-lf --noise), default 0.01")
    ap.add_argument("--loss", type=float, default=0.05, help="radio loss per receiver, default 0.05")
    ap.add_argument("--out", default=None, help="run folder (default runs/<time>-exp-001)")
    ap.add_argument("--arena", action="store_true", help="the default: the lockstep ODE arena")
    ap.add_argument("--kinematic", action="store_true",
                    help="sim-lf instead (kinematic unicycles): Table 1 in both modes, E1, E2")
    a = ap.parse_args()
    if not os.access(SIM, os.X_OK):
        sys.exit("exp_001: %s missing: run make build" % SIM)
    out = a.out or os.path.join(ROOT, "runs", datetime.datetime.now().strftime("%Y%m%d-%H%M%S") + "-exp-001")
    os.makedirs(out, exist_ok=True)
    missed = []
    if not a.kinematic:
        return arena(out)

    print("paper 001, Table 1 (S001-T1..T7): leader on its 2292 mm circle, 120 s, statistics over 30-120 s")
    print("ours: sim-lf, kinematic unicycles, firmware odometry (noise %g), 5 Hz radio, one-sample delay,"
          " loss %g; seed = row number" % (a.noise, a.loss))
    print("%l = 100 |dl| / l^d, %phi = 100 |dphi| / phi^d (the table's convention); %theta = 100 theta_e / 360"
          " (ours: the paper's formula is not recoverable)")
    print("* theta_e is geometric on this circle for phi^d != 270 (atan(h/R) = 4.4 deg at 90; 20-29 deg"
          " collateral): rows T5-T7 stay out of the theta mean\n")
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

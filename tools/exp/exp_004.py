#!/usr/bin/env python3
"""Paper 004 experiments: the wedge that collapses to a column at
an obstacle (S004-1) and the l-psi plus l-l check (S004-2), in the
distributed and the centralized mode (Chikurtev & Grueva; the laws in the
form of Desai, Ostrowski & Kumar).

    build/venv/bin/python tools/exp/exp_004.py [--seeds N] [--out DIR] [--kinematic] [--bus]
    build/venv/bin/python tools/exp/exp_004.py --avr [--seeds N] [--duration S]   (make exp-004 AVR=1)

In the lockstep arena, in one process (tools/launch/run.py --in-process;
--bus: the processes on LCM, the same truth hashes), each robot's own
firmware in the leader-follower mode on ODE (P3-DX): S004-1
(scenarios/paper004_s1.yaml) in both modes over seeds 1..N, per follower the
steady-state |L^d - L| and |psi^d - psi| in the wedge and in the column, the
switch times, the minimum separation and the distance to the box,
`collisions: N`; then S004-2 (scenarios/paper004_s2.yaml: robot 2 l-psi,
robot 3 l-l, on the states heard at 10 Hz) distributed, centralized (robot 1
computes the followers' commands and sends them) and distributed on the
arena's kinematic engine, the final L_12, psi_12, L_13, L_23 of the truth
against our check values. --kinematic (make exp-004 KIN=1) runs all of it on
the arena's kinematic engine (run.py --kinematic: ideal unicycles, the same
firmware, radio, slip and loss). Paper 004 reports no numbers, so every
figure here is ours. Exit 1 if a bar (docs/paper001_004.md) is missed (printed).
--avr (make exp-004 AVR=1): S004-1's four followers on their ATmega328P images
under simavr (scenarios/paper004_avr.yaml: no box and no sonars, the AVR HAL
reads no range sensor), in both modes, each run beside the same seed all
host-built: per follower the mean wedge errors, contacts, the images'
statuses, broadcasts, bad frames and worst robot_step cycles.
"""
import argparse
import datetime
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path[:0] = [os.path.join(ROOT, "tools", d) for d in ("launch", "log", "bench", "exp")]
import results  # noqa: E402
ENGINE = "ODE"   # or the arena's kinematic engine (--kinematic: make exp-004 KIN=1)
CHECK = {"L12_mm": 1000.0, "psi12_deg": 135.0, "L13_mm": 1000.0, "L23_mm": 1200.0}   # S004-2 check values (ours)


def plot_paths(paths, png, box, title, dot_every):
    """paths: [(xs, ys)] per robot, the leader first; a dot every dot_every samples (10 s)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(9, 4))
    for i, (xs, ys) in enumerate(paths):
        ax.plot(xs, ys, label="leader" if i == 0 else "follower %d" % i)
        ax.plot(xs[::dot_every], ys[::dot_every], "k.", ms=3)
    if box:
        cx, cy, hx, hy = box
        ax.add_patch(plt.Rectangle((cx - hx, cy - hy), 2 * hx, 2 * hy, color="gray"))
    ax.set_aspect("equal")
    finish_plot(fig, ax, png, "x [mm]", "y [mm]", title + " (dots every 10 s)")


def finish_plot(fig, ax, png, xlabel, ylabel, title):
    """Label, legend and write a figure, then close it."""
    import matplotlib.pyplot as plt
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(png, dpi=80)
    plt.close(fig)


def arena_final(log, h_mm=100.0):
    """The last SIM_TICK's true L_12, psi_12 [deg], L_13, L_23: robot j's front point (h_mm ahead) from
    robot i's axle centre, psi against robot i's heading."""
    import math
    import lcmlog
    last = None
    for m in lcmlog.messages(log, channels=["SIM_TICK"]):
        if m.msg is not None:
            last = m.msg
    if last is None:
        sys.exit("exp_004: %s: no SIM_TICK" % log)
    tr = {r.robot_id: r for r in last.truth}

    def pair(i, j):
        a, b = tr[i], tr[j]
        x = b.x_mm + h_mm * math.cos(b.theta_rad) - a.x_mm
        y = b.y_mm + h_mm * math.sin(b.theta_rad) - a.y_mm
        return math.hypot(x, y), math.degrees(math.atan2(y, x) - a.theta_rad) % 360.0
    return {"L12_mm": pair(1, 2)[0], "psi12_deg": pair(1, 2)[1], "L13_mm": pair(1, 3)[0], "L23_mm": pair(2, 3)[0]}


def arena_s2(out, res):
    """S004-2 in the arena, ODE and kinematic engine; the missed bars (its table into res)."""
    from runlib import measured_run
    src = os.path.join(ROOT, "scenarios", "paper004_s2.yaml")
    cen = os.path.join(out, "paper004_s2_centralized.yaml")
    with open(src) as f:
        text = f.read()
    with open(cen, "w") as g:
        g.write(text.replace("  predict: true\n", "  predict: true\n  mode: centralized\n"))
    if not os.path.exists(os.path.join(out, "models")):   # robot_model: p3dx is read next to the file
        os.symlink(os.path.join(ROOT, "scenarios", "models"), os.path.join(out, "models"))
    print("paper 004, S004-2 in the lockstep arena (%s): scenarios/paper004_s2.yaml, each robot's own firmware;"
          % ENGINE)
    print("robot 1 wanders at 300 mm/s, 0.05 rad/s; robot 2 l-psi (1000 mm, 135 deg) on it, robot 3 l-l (1000 mm to")
    print("robot 1, 1200 mm to robot 2); states heard at 10 Hz; final values after 20 s, truth (ours; check values ours)")
    print("distributed: each follower computes its command from the states it hears; centralized (mode: centralized):")
    print("robot 1 computes both followers' commands from their heard states and sends them (KIND_COMMAND), in turn")
    missed = []
    rows = [("%s, distributed" % ENGINE, src, ()), ("%s, centralized" % ENGINE, cen, ())]
    if ENGINE == "ODE":
        rows.append(("kinematic, distrib.", src, ("--kinematic",)))
    t = res.table("S004-2: l-psi and l-l, final values after 20 s (truth)",
                  "scenarios/paper004_s2.yaml: robot 1 wanders at 300 mm/s, 0.05 rad/s (ours); robot 2 l-psi (1000 mm, "
                  "135 deg), robot 3 l-l (1000 mm to robot 1, 1200 mm to robot 2); states heard at 10 Hz; the paper "
                  "gives no values: the check values are the desired ones (ours), the bar within 1 %")
    for name, path, args in rows:
        run_dir, summary = measured_run(path, *args, runs_dir=out)
        r = arena_final(os.path.join(run_dir, "bus.lcmlog"))
        res.hash("S004-2 %s" % name, summary.get("truth_hash"))
        for k, want in CHECK.items():
            ok = abs(r[k] - want) <= 0.01 * want
            t.row("%s %s" % (name, k), None, round(r[k], 2), "check value %g (ours)" % want,
                  "centralized: robot 1 computes the commands (ours)" if "central" in name else "",
                  "held (within 1 %)" if ok else "missed (not within 1 %)")
        odo = ", ".join("R%02d %.0f mm" % (x["id"], x["odom_error_mm"]) for x in summary["robots"])
        print("  %-19s L_12 %7.1f  psi_12 %6.2f deg  L_13 %7.1f  L_23 %7.1f mm   (check 1000, 135, 1000, 1200);"
              " odometry error at the end: %s; truth hash %s"
              % (name, r["L12_mm"], r["psi12_deg"], r["L13_mm"], r["L23_mm"], odo, summary.get("truth_hash")))
        for k, want in CHECK.items():
            if abs(r[k] - want) > 0.01 * want:
                missed.append("S004-2 arena (%s): %s %.2f not within 1 %% of %g" % (name, k, r[k], want))
    return missed


BOX = (8000.0, 300.0, 300.0, 300.0)   # S004-1's box: centre and half sizes [mm]


def wedge_slot(k, mode):
    """(robot followed, L^d [mm], psi^d [deg]) of follower number k (robot k + 1) in the mode, lfwedge's rule."""
    if mode == 2:
        return k, 800.0, 180.0
    m = (k + 1) // 2
    return 1, m * math.hypot(600.0, 600.0), 135.0 if k % 2 else 225.0


def arena_s1_run(path, out, seed, h_mm=150.0, args=(), in_process=None):
    """One S004-1 run in the arena: switch times, steady-state errors per follower and mode, separations."""
    import lcmlog
    from runlib import measured_run
    run_dir, summary = measured_run(path, "--seed", str(seed), *args, runs_dir=out, in_process=in_process)
    log = os.path.join(run_dir, "bus.lcmlog")
    mode, switches, ticks = 1, [], []
    for m in lcmlog.messages(log, channels=["RADIO_R01", "SIM_TICK"]):
        if m.msg is None:
            continue
        if m.channel == "RADIO_R01" and m.msg.kind == 1 and m.msg.arg in (1, 2) and m.msg.arg != mode:
            mode = m.msg.arg
            switches.append((m.msg.utime * 1e-6, mode))
        elif m.channel == "SIM_TICK":
            ticks.append((m.msg.utime * 1e-6, mode, {r.robot_id: r for r in m.msg.truth}))
    col = [t for t, md in switches if md == 2]
    wed = [t for t, md in switches if md == 1]
    end = ticks[-1][0]
    # steady state: the column from 4 s after it forms to the wedge's return, the wedge from 8 s after it
    # re-forms to the end (before the first column: from 10 s to the column)
    windows = {2: [(c + 4.0, w) for c, w in zip(col, wed + [end])],
               1: [(10.0, col[0] if col else end)] + [(w + 8.0, c) for w, c in zip(wed, col[1:] + [end])]}
    err = {(k, md): [0.0, 0.0, 0] for k in range(1, 5) for md in (1, 2)}
    min_obst = 1e9
    for t, md, tr in ticks:
        for r in tr.values():
            dx = max(abs(r.x_mm - BOX[0]) - BOX[2], 0.0)
            dy = max(abs(r.y_mm - BOX[1]) - BOX[3], 0.0)
            min_obst = min(min_obst, math.hypot(dx, dy))
        if not any(a <= t < b for a, b in windows[md]):
            continue
        for k in range(1, 5):
            lead, ld, psid = wedge_slot(k, md)
            a, b = tr[lead], tr[k + 1]
            x = b.x_mm + h_mm * math.cos(b.theta_rad) - a.x_mm
            y = b.y_mm + h_mm * math.sin(b.theta_rad) - a.y_mm
            e = err[(k, md)]
            e[0] += abs(math.hypot(x, y) - ld)
            e[1] += abs(math.remainder(math.radians(math.degrees(math.atan2(y, x) - a.theta_rad) - psid), 2 * math.pi))
            e[2] += 1
    v = summary["validator"]
    return {"col": col, "wed": wed, "err": err, "min_sep": v["min_separation_mm"], "min_obst": min_obst,
            "collisions": v["robot_robot_contacts"] + v["robot_obstacle_contacts"], "hash": summary.get("truth_hash"),
            "run": run_dir, "ticks": ticks, "summary": summary}


# make exp-004 AVR=1 (--avr): S004-1's followers on their ATmega328P images (scenarios/paper004_avr.yaml: the
# AVR HAL reads no range sensor, so no sonars and no box, and the formation stays a wedge), in both modes, each
# beside the same scenario and seed all host-built
AVR_SCENARIO = os.path.join(ROOT, "scenarios", "paper004_avr.yaml")
AVR_FOLLOWERS = (2, 3, 4, 5)


def avr_twin(text):
    """The AVR scenario's text all host-built (its followers' board and modes keys dropped), and how many
    followers were on the AVR."""
    import re
    text, n = re.subn(r"board: uno, modes: \[lf\], ", "", text)
    return text.replace("name: paper004_avr", "name: paper004_avr_host"), n


def avr_lines(stderr_text):
    """{robot: (statuses, broadcasts, bad frames, frames not queued, robot_step worst cycles, its ms)} from the
    AVR runner's summary lines (sim/avrsim/main.c)."""
    import re
    return {int(r): (int(a), int(b), int(c), int(d), int(e), float(f)) for r, a, b, c, d, e, f in re.findall(
        r"^R(\d\d): AVR \S+ .* simulated: (\d+) statuses, (\d+) broadcasts, (\d+) bad frames, (\d+) frames not "
        r"queued, .*robot_step: worst (\d+) cycles \(([\d.]+) ms\)", stderr_text, re.M)}


def avr_mode_texts(text):
    """The AVR scenario in both modes: [(mode, text)], distributed as written, centralized by its mode key."""
    if "  mode: distributed\n" not in text:
        sys.exit("exp_004: %s: no 'mode: distributed' line" % AVR_SCENARIO)
    return [("distributed", text), ("centralized", text.replace("  mode: distributed\n", "  mode: centralized\n"))]


def wedge_means(r):
    """Per follower number k (1..4): (mean |L^d - L| [mm], mean |psi^d - psi| [deg], samples) in the wedge."""
    return {k: (e[0] / e[2], math.degrees(e[1] / e[2]), e[2]) if e[2] else (math.inf, math.inf, 0)
            for k, e in ((k, r["err"][(k, 1)]) for k in range(1, 5))}


def avr(out, seeds, res, duration=None):
    """make exp-004 AVR=1: per mode and seed, the AVR run beside its all-host twin; the missed bars."""
    with open(AVR_SCENARIO) as f:
        text = f.read()
    host_text, n = avr_twin(text)
    if n != len(AVR_FOLLOWERS):
        sys.exit("exp_004: %s: %d AVR followers, expected %d" % (AVR_SCENARIO, n, len(AVR_FOLLOWERS)))
    dur = ("--duration", str(duration)) if duration else ()
    print("paper 004, S004-1's followers on their ATmega328P images (Uno) in simavr, lockstep, beside the same seed "
          "all host-built: %s (ours: no box and no sonars, since the AVR HAL reads no range sensor, so the "
          "formation stays a wedge; the P3-DX's encoder counted at a fifth, 3830 counts a wheel turn, so the "
          "Uno's pin interrupts carry it); mean |L^d - L|, |psi^d - psi| per follower in the wedge from 10 s on, "
          "truth, robot 1's axle to the follower's front point 150 mm ahead; all figures ours"
          % os.path.relpath(AVR_SCENARIO, ROOT))
    t = res.table("S004-1 with its followers on ATmega328P images (simavr) beside all host-built",
                  "scenarios/paper004_avr.yaml: S004-1 without the box and the sonars (ours: the AVR HAL reads no "
                  "range sensor), encoder 3830 counts a turn (ours); followers 2-5 on Uno images; wedge from 10 s on")
    missed = []
    for mode, mtext in avr_mode_texts(text):
        paths = {}
        for label, body in (("host", avr_mode_texts(host_text)[0 if mode == "distributed" else 1][1]),
                            ("avr", mtext)):
            paths[label] = os.path.join(out, "paper004_avr_%s_%s.yaml" % (mode, label))
            with open(paths[label], "w") as f:
                f.write(body)
        print("\n%s:" % mode)
        for seed in range(1, seeds + 1):
            got = {}
            for label in ("host", "avr"):
                r = arena_s1_run(paths[label], out, seed, args=dur, in_process=False)
                st = avr_lines(open(os.path.join(r["run"], "stderr.txt")).read())
                got[label] = (wedge_means(r), r, st)
                res.hash("S004-1 AVR scenario %s %s seed %d" % (mode, label, seed), r["hash"])
            (h, hr, _), (a, ar, st) = got["host"], got["avr"]
            print("  seed %d: contacts %d (all host-built %d), min separation %.0f mm (%.0f); switches to the column: "
                  "%d (%d); truth hash %s (%s)" % (seed, ar["collisions"], hr["collisions"], ar["min_sep"],
                                                   hr["min_sep"], len(ar["col"]), len(hr["col"]), ar["hash"],
                                                   hr["hash"]))
            for k in range(1, 5):
                rid = k + 1
                s_ = st.get(rid, (0, 0, -1, -1, 0, 0.0))
                print("    F%d (R%02d on the AVR): |dl| %6.1f mm (host-built %6.1f), |dphi| %5.2f deg (%5.2f); "
                      "statuses / broadcasts / bad frames / not queued %d/%d/%d/%d; robot_step worst %d cycles "
                      "(%.2f ms)" % ((k, rid, a[k][0], h[k][0], a[k][1], h[k][1]) + s_))
                t.row("%s seed %d F%d (R%02d) mean |L^d - L|, |psi^d - psi| in the wedge" % (mode, seed, k, rid), None,
                      "%.1f mm, %.2f deg" % (a[k][0], a[k][1]),
                      "all host-built: %.1f mm, %.2f deg" % (h[k][0], h[k][1]),
                      "R%02d on its ATmega328P image (ours)" % rid)
            t.row("%s seed %d contacts" % (mode, seed), None, ar["collisions"],
                  "all host-built: %d" % hr["collisions"], "", "held (0)" if not ar["collisions"] else "missed (> 0)")
            sys.stdout.flush()
            if ar["collisions"] or hr["collisions"]:
                missed.append("S004-1 AVR %s seed %d: contacts %d (all host-built %d)"
                              % (mode, seed, ar["collisions"], hr["collisions"]))
            if sorted(st) != list(AVR_FOLLOWERS) or any(v[2] for v in st.values()):
                missed.append("S004-1 AVR %s seed %d: AVR lines %s" % (mode, seed, st))
    return missed


def plot_s1(res, png_path, png_err, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ticks = res["ticks"]
    plot_paths([([tr[rid].x_mm for _, _, tr in ticks], [tr[rid].y_mm for _, _, tr in ticks]) for rid in sorted(ticks[0][2])],
               png_path, BOX, title + " (truth)", 1000)
    fig, ax = plt.subplots(figsize=(8, 3))
    for k in range(1, 5):
        t, e = [], []
        for tt, md, tr in ticks[::10]:
            lead, ld, _ = wedge_slot(k, md)
            a, b = tr[lead], tr[k + 1]
            t.append(tt)
            e.append(math.hypot(b.x_mm + 150 * math.cos(b.theta_rad) - a.x_mm,
                                b.y_mm + 150 * math.sin(b.theta_rad) - a.y_mm) - ld)
        ax.plot(t, e, label="follower %d" % k)
    for c in res["col"]:
        ax.axvline(c, color="red", ls="--", lw=0.8)
    for w in res["wed"]:
        ax.axvline(w, color="green", ls="--", lw=0.8)
    ax.set_ylim(-1500, 1500)
    finish_plot(fig, ax, png_err, "t [s]", "L - L^d [mm]", title + ": separation error (column red, wedge green)")


def arena_s1(out, seeds, res):
    """S004-1 in the arena in both modes over seeds 1..N; the missed bars (its table into res)."""
    src = os.path.join(ROOT, "scenarios", "paper004_s1.yaml")
    cen = os.path.join(out, "paper004_s1_centralized.yaml")
    if not os.path.exists(os.path.join(out, "models")):   # robot_model: p3dx is read next to the file
        os.symlink(os.path.join(ROOT, "scenarios", "models"), os.path.join(out, "models"))
    with open(src) as f, open(cen, "w") as g:
        g.write(f.read().replace("  mode: distributed\n", "  mode: centralized\n"))
    print("paper 004, S004-1 in the lockstep arena (%s): scenarios/paper004_s1.yaml, P3-DX, each robot's own firmware;"
          % ENGINE)
    print("leader on its polyline by pure pursuit at 300 mm/s; followers 1-4 (odd left, even right) in the wedge by")
    print("l-psi; a column on the leader's recorded way while the box is within 1 m; 1 % wheel slip, 10 Hz states,")
    print("5 % lost; 60 s; steady state: 4 s after the column forms to the wedge's return, 8 s after the wedge")
    print("re-forms to the end; separation: the validator's footprint circles' gap (negative: the circles overlap,")
    print("not a contact); all figures ours (paper 004 gives none)")
    missed = []
    t = res.table("S004-1: wedge, column at the box, wedge again (arena, %s)" % ENGINE,
                  "scenarios/paper004_s1.yaml, P3-DX, leader on its polyline by pure pursuit at 300 mm/s; 1 %% wheel "
                  "slip, 10 Hz states, 5 %% lost; 60 s; %d seed(s); steady state 4 s after the column forms, 8 s after "
                  "the wedge re-forms (ours); paper 004 gives no numbers" % seeds)
    for mode, path in (("distributed", src), ("centralized", cen)):
        print("\n%s (%s):" % (mode, "each follower computes its command from the states it hears" if mode ==
                              "distributed" else "the leader computes every follower's command and sends it"))
        total, sums = 0, {}
        for seed in range(1, seeds + 1):
            r = arena_s1_run(path, out, seed)
            total += r["collisions"]
            res.hash("S004-1 %s seed %d" % (mode, seed), r["hash"])
            for key, v in r["err"].items():
                acc = sums.setdefault(key, [0.0, 0.0, 0])
                acc[0], acc[1], acc[2] = acc[0] + v[0], acc[1] + v[1], acc[2] + v[2]
            switched = bool(r["col"]) and len(r["wed"]) == len(r["col"])
            t.row("%s seed %d: column formed, wedge re-formed" % (mode, seed), None,
                  "column %s s, wedge %s s" % (["%.2f" % x for x in r["col"]], ["%.2f" % x for x in r["wed"]]), "",
                  "centralized: the leader computes the commands (ours)" if mode == "centralized" else "",
                  "held" if switched else "missed")
            cells = []
            for k in range(1, 5):
                w, c = r["err"][(k, 1)], r["err"][(k, 2)]
                cells.append("F%d wedge %s column %s" % (k, "%.0f mm %.1f deg" % (w[0] / w[2], math.degrees(w[1] / w[2]))
                                                         if w[2] else "--",
                                                         "%.0f mm %.1f deg" % (c[0] / c[2], math.degrees(c[1] / c[2]))
                                                         if c[2] else "--"))
            print("  seed %d: to column %s s, to wedge %s s; min separation %.0f mm, min axle centre to the box %.0f mm;"
                  " collisions: %d; truth hash %s" % (seed, ["%.2f" % t for t in r["col"]], ["%.2f" % t for t in r["wed"]],
                                                     r["min_sep"], r["min_obst"], r["collisions"], r["hash"]))
            print("          |L^d - L|, |psi^d - psi|: " + "; ".join(cells))
            if not r["col"] or len(r["wed"]) != len(r["col"]):
                missed.append("S004-1 %s %s seed %d: the column did not form and the wedge re-form (%s, %s)"
                              % (ENGINE, mode, seed, r["col"], r["wed"]))
            if seed == 1:
                plot_s1(r, os.path.join(out, "s1_%s_path.png" % mode), os.path.join(out, "s1_%s_error.png" % mode),
                        "S004-1 %s, seed 1 (arena, %s, ours)" % (mode, ENGINE))
        print("  collisions: %d (robot-robot and robot-obstacle, %d seeds)" % (total, seeds))
        for k in range(1, 5):
            for shape, key in (("wedge", (k, 1)), ("column", (k, 2))):
                v = sums.get(key)
                if v and v[2]:
                    t.row("%s F%d |L^d - L|, |psi^d - psi| in the %s (mean, steady state)" % (mode, k, shape), None,
                          "%.0f mm, %.1f deg" % (v[0] / v[2], math.degrees(v[1] / v[2])))
        t.row("%s collisions (robot-robot and robot-obstacle)" % mode, None, total, "", "",
              "held (0)" if not total else "missed (> 0)")
        if total:
            missed.append("S004-1 %s %s: %d collisions over %d seeds" % (ENGINE, mode, total, seeds))
    res.figure("s1_distributed_path.png", "S004-1 distributed, seed 1: paths (truth)")
    res.figure("s1_distributed_error.png", "S004-1 distributed, seed 1: separation error, switches dashed")
    res.figure("s1_centralized_path.png", "S004-1 centralized, seed 1: paths (truth)")
    return missed


def main():
    global ENGINE
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seeds", type=int, default=3, help="S004-1 seeds 1..N (default 3)")
    ap.add_argument("--out", default=None, help="run folder (default runs/<time>-exp-004)")
    ap.add_argument("--arena", action="store_true", help="the default: the lockstep ODE arena")
    ap.add_argument("--kinematic", action="store_true", help="the same on the arena's kinematic engine (ideal unicycles)")
    ap.add_argument("--bus", action="store_true", help="run the processes on LCM (tools/launch/run.py without --in-process; the same truth hashes, slower)")
    ap.add_argument("--avr", action="store_true", help="S004-1's followers on their ATmega328P images in simavr "
                    "(scenarios/paper004_avr.yaml), both modes, each beside the same seed all host-built "
                    "(make exp-004 AVR=1); --seeds N of it")
    ap.add_argument("--duration", type=float, default=None, help="--avr: override the runs' 60 s [s]")
    a = ap.parse_args()
    import runlib  # noqa: E402
    runlib.IN_PROCESS = not a.bus   # in one process (tools/launch/run.py --in-process) unless --bus
    runlib.KINEMATIC = a.kinematic  # on the arena's kinematic engine (tools/launch/run.py --kinematic)
    if a.kinematic:
        ENGINE = "kinematic engine"
    out = a.out or os.path.join(ROOT, "runs", datetime.datetime.now().strftime("%Y%m%d-%H%M%S") + "-exp-004")
    os.makedirs(out, exist_ok=True)
    res = results.Results("004", "Chikurtev & Grueva: leader-follower wedge and column, l-psi and l-l")
    if a.avr:
        res.note("Paper 004 reports no numbers: every figure is ours. S004-1's followers on their ATmega328P "
                 "images under simavr in lockstep beside the same runs all host-built (scenarios/paper004_avr.yaml).")
        missed = avr(out, a.seeds, res, a.duration)
        res.write(out)
        return runlib.finish(out, missed, "004")
    res.note("Paper 004 reports no numbers: every figure is ours, judged against our bars (docs/paper001_004.md). "
             "Each robot runs its own firmware in the lockstep arena (%s), in one process." % ENGINE)
    missed = arena_s1(out, a.seeds, res)
    print()
    missed += arena_s2(out, res)
    res.write(out)
    tag = "kin" if a.kinematic else "arena"
    return runlib.finish(out, missed, "004", [("s1_distributed_path.png", "paper004_%s_s1_path.png" % tag),
                                              ("s1_distributed_error.png", "paper004_%s_s1_error.png" % tag),
                                              ("s1_centralized_path.png", "paper004_%s_s1_centralized_path.png" % tag)])


if __name__ == "__main__":
    sys.exit(main())

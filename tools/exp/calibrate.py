#!/usr/bin/env python3
"""UMBmark calibration in the arena (Borenstein & Feng 1996, "Measurement and
correction of systematic odometry errors in mobile robots"): drive the
bidirectional square, measure where each run really ends, and fit the
effective wheel base and the wheel-diameter ratio E_d that the firmware
then uses.

    build/venv/bin/python tools/exp/calibrate.py --from scenarios/drift_tags.yaml
        [--side-mm 2000] [--runs 5] [--rounds 5] [--seed 101] [--out runs/calibration.yaml] [--verify]

The robots get the robot_model and the faults of the --from scenario (what
the experiment will run under), start facing +x and drive a square of
--side-mm by their own odometry, --runs times clockwise and --runs times
counter-clockwise (every run a robot of one arena run, each with its own
random streams). The only thing measured is each run's true end position
against its start, as a tape on the floor would give it: the arena's truth at
the end, nothing during the run. From the centres of gravity of the CW and
CCW end errors (x along the first side):

    alpha = (x_cw + x_ccw) / (-4 L)        beta = (x_cw - x_ccw) / (-4 L)   [rad]
    R = (L / 2) / sin(beta / 2)            E_d = (R + b/2) / (R - b/2)
    E_b = (pi/2) / (pi/2 - alpha)          b_actual = E_b * b_nominal

(eqs 13-17 of the paper; the signs are for this arena's frame and checked by
tests/integration/run_all.py on a simulated robot with known errors). The
formulas hold for small errors, so the fit is repeated --rounds times, each
round driving with the calibration so far. Writes
--out, a scenario fragment the experiments append to their scenario:

    calibration: {wheel_base_mm: ..., wheel_diameter_ratio: ...}

--verify runs the square again with that calibration and prints both
UMBmark measures E_max,syst (the larger distance of the two centres of
gravity from the start). Exit 0; 1 if a run failed; 2 for bad input.
"""
import argparse
import math
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path[:0] = [os.path.join(ROOT, "tools", d) for d in ("launch", "log", "bench")]


def umbmark_fit(cw, ccw, side_mm, wheel_base_mm):
    """cw, ccw: lists of true end errors (x, y) [mm] in the start frame (x along
    the first side, facing +x, CW = right turns). Returns a dict with the
    centres of gravity, alpha, beta [rad], E_d, E_b and the fitted wheel base [mm]."""
    x_cw = sum(e[0] for e in cw) / len(cw)
    y_cw = sum(e[1] for e in cw) / len(cw)
    x_ccw = sum(e[0] for e in ccw) / len(ccw)
    y_ccw = sum(e[1] for e in ccw) / len(ccw)
    alpha = (x_cw + x_ccw) / (-4.0 * side_mm)
    beta = (x_cw - x_ccw) / (-4.0 * side_mm)
    half_b = 0.5 * wheel_base_mm
    if abs(beta) < 1e-12:
        e_d = 1.0
    else:
        radius = (0.5 * side_mm) / math.sin(0.5 * beta)
        e_d = (radius + half_b) / (radius - half_b)
    e_b = (math.pi / 2) / (math.pi / 2 - alpha)
    return {"x_cw": x_cw, "y_cw": y_cw, "x_ccw": x_ccw, "y_ccw": y_ccw, "alpha": alpha, "beta": beta,
            "E_d": e_d, "E_b": e_b, "wheel_base_mm": e_b * wheel_base_mm,
            "E_max_syst": max(math.hypot(x_cw, y_cw), math.hypot(x_ccw, y_ccw))}


def top_block(text, key):
    """The top-level YAML block `key:` of text, verbatim (with its indented lines), or ''."""
    m = re.search(r"^%s:.*(?:\n(?:[ \t#].*|))*" % re.escape(key), text, re.M)
    return m.group(0).rstrip() + "\n" if m else ""


def model_number(block, key, default):
    m = re.search(r"\b%s:\s*([-\d.]+)" % key, block)
    return float(m.group(1)) if m else default


def square_scenario(src_text, side_mm, runs, calibration=""):
    """A scenario of 2 * runs robots, each driving one UMBmark square: robots
    1..runs clockwise, runs+1..2 runs counter-clockwise."""
    gap = side_mm + 800.0        # an uncalibrated robot may end a side away: room, and no walls
    width = gap + runs * (side_mm + gap)
    height = 2 * side_mm + 3 * gap
    lines = ["# UMBmark bidirectional square (tools/exp/calibrate.py); generated, do not edit",
             "name: umbmark", "seed: 101", "duration_s: %d" % int(8 * side_mm / 100 + 120),
             "arena: {x_mm: [0, %d], y_mm: [0, %d], walls: false}" % (width, height)]
    out = "\n".join(lines) + "\n" + top_block(src_text, "robot_model") + top_block(src_text, "faults") + calibration
    out += "robots:\n"
    starts = []
    for k in range(runs):
        x0 = gap + k * (side_mm + gap)
        starts.append((k + 1, x0, gap + side_mm, -90))           # CW: square below the start
        starts.append((runs + k + 1, x0, 2 * gap + side_mm, 90))  # CCW: square above
    for rid, x0, y0, turn in sorted(starts):
        out += ("  - id: %d\n    start: {x_mm: %g, y_mm: %g, theta_deg: 0}\n    tasks_repeat: 4\n"
                "    tasks: [{straight_mm: %g}, {rotate_deg: %d}]\n" % (rid, x0, y0, side_mm, turn))
    return out, {rid: (x0, y0) for rid, x0, y0, _ in starts}


def drive_squares(src_text, side_mm, runs, seed, work_dir, calibration=""):
    """Run the squares; (cw errors, ccw errors) as (x, y) [mm] of the true end minus the start."""
    import plot_run
    from runlib import measured_run
    text, starts = square_scenario(src_text, side_mm, runs, calibration)
    path = os.path.join(work_dir, "umbmark%s.yaml" % ("_calibrated" if calibration else ""))
    with open(path, "w") as f:
        f.write(text)
    # the arena judges each square against its commanded end and fails the
    # run: that end error is what UMBmark measures, so only a run that did
    # not reach its end is an error
    run_dir, _ = measured_run(path, "--seed", str(seed), runs_dir=os.path.join(work_dir, "runs"))
    truth, _, _ = plot_run.read_run(os.path.join(run_dir, "bus.lcmlog"))
    cw, ccw = [], []
    for rid, (x0, y0) in starts.items():
        tr = truth[rid]
        x, y, _ = tr[max(tr)]
        (cw if rid <= runs else ccw).append((x - x0, y - y0))
    return cw, ccw, os.path.relpath(run_dir)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--from", dest="src", default=os.path.join(ROOT, "scenarios", "drift_tags.yaml"),
                    help="scenario whose robot_model and faults to calibrate under (default drift_tags)")
    ap.add_argument("--side-mm", type=float, default=2000.0,
                    help="side of the square (paper: 4 m; default 2 m, the drift arena's size)")
    ap.add_argument("--runs", type=int, default=5, help="runs in each direction (paper: 5)")
    ap.add_argument("--seed", type=int, default=101, help="master seed of the calibration run")
    ap.add_argument("--out", default=os.path.join(ROOT, "runs", "calibration.yaml"))
    ap.add_argument("--rounds", type=int, default=5, help="UMBmark rounds, each with the fit so far")
    ap.add_argument("--verify", action="store_true", help="drive the squares once more with the final fit")
    a = ap.parse_args()
    if not os.path.isfile(a.src):
        print("calibrate: %s: cannot read the scenario" % a.src, file=sys.stderr)
        sys.exit(2)
    if not (500 <= a.side_mm <= 20000) or not (1 <= a.runs <= 15) or not (1 <= a.rounds <= 10):
        print("calibrate: --side-mm must be in [500, 20000], --runs in [1, 15], --rounds in [1, 10]",
              file=sys.stderr)
        sys.exit(2)
    src_text = open(a.src).read()
    if re.search(r"^calibration:", src_text, re.M):
        print("calibrate: %s has a calibration section already; calibrate from the uncalibrated robot"
              % a.src, file=sys.stderr)
        sys.exit(2)
    base_mm = model_number(top_block(src_text, "robot_model"), "wheel_base_mm", 120.0)
    work = os.path.dirname(os.path.abspath(a.out))
    os.makedirs(work, exist_ok=True)

    print("UMBmark: %g mm square, %d runs CW and %d CCW per round, %d rounds, faults of %s, seed %d+"
          % (a.side_mm, a.runs, a.runs, a.rounds, os.path.relpath(a.src), a.seed))
    # Borenstein's formulas are small-error approximations: with this
    # robot's short wheel base a 1 % wheel difference bends a 2 m side by
    # 10 deg, so the fit is repeated with the calibration so far until the
    # residual is small (each round a user's UMBmark run)
    base_now_mm, ratio_now, section, history = base_mm, 1.0, "", []
    for k in range(a.rounds):
        cw, ccw, run_dir = drive_squares(src_text, a.side_mm, a.runs, a.seed + k, work, section)
        fit = umbmark_fit(cw, ccw, a.side_mm, base_now_mm)
        history.append((k + 1, a.seed + k, fit["E_max_syst"], base_now_mm, ratio_now, run_dir))
        print("  round %d (seed %d, firmware wheel base %.2f mm, E_d %.5f): CW cg (%.1f, %.1f) mm, "
              "CCW cg (%.1f, %.1f) mm, E_max,syst %.1f mm"
              % (k + 1, a.seed + k, base_now_mm, ratio_now, fit["x_cw"], fit["y_cw"], fit["x_ccw"],
                 fit["y_ccw"], fit["E_max_syst"]))
        print("    alpha %.3f deg, beta %.3f deg -> E_b %.5f, E_d %.5f"
              % (math.degrees(fit["alpha"]), math.degrees(fit["beta"]), fit["E_b"], fit["E_d"]))
        base_now_mm, ratio_now = fit["wheel_base_mm"], ratio_now * fit["E_d"]
        section = "calibration: {wheel_base_mm: %.3f, wheel_diameter_ratio: %.6f}\n" % (base_now_mm, ratio_now)
    with open(a.out, "w") as f:
        f.write("# UMBmark calibration (tools/exp/calibrate.py): %g mm square, %d CW + %d CCW runs a round,\n"
                "# faults of %s, nominal wheel base %g mm\n" % (a.side_mm, a.runs, a.runs, os.path.relpath(a.src), base_mm))
        for k, seed, emax, b, r, run_dir in history:
            f.write("# round %d, seed %d, with wheel base %.2f mm, E_d %.5f: E_max,syst %.1f mm (%s)\n"
                    % (k, seed, b, r, emax, run_dir))
        f.write(section)
    print("wrote %s: %s" % (os.path.relpath(a.out), section.strip()))
    if a.verify:
        seed = a.seed + a.rounds
        cw, ccw, _ = drive_squares(src_text, a.side_mm, a.runs, seed, work, section)
        after = umbmark_fit(cw, ccw, a.side_mm, base_now_mm)
        print("verify (seed %d): E_max,syst %.1f mm with the calibration (CW cg (%.1f, %.1f), CCW cg (%.1f, %.1f)),"
              " %.1f mm uncalibrated" % (seed, after["E_max_syst"], after["x_cw"], after["y_cw"], after["x_ccw"],
                                         after["y_ccw"], history[0][2]))


if __name__ == "__main__":
    main()

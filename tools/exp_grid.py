#!/usr/bin/env python3
"""Grid experiment (issue 3, paper 003's arena): a 40-primitive tour of the
7 x 7 grid with noisy encoders, over many seeds.

    build/venv/bin/python tools/exp_grid.py [--seeds 1-20] [--scenario FILE] [--out DIR]

For each seed it runs the scenario (default scenarios/grid_tour.yaml) at
SPEED=max and checks, from the run's log:
  * the robot ends in the commanded cell (its true position is inside it);
  * after every turn (L or R) its true heading is within 2 deg of the grid
    direction it was turning to; the turn's end is the first status report
    that counts the turn done, and the truth at that same instant is used.
Prints one line per seed and a summary; writes turns.png (every turn's
heading error, all seeds) into --out. Exit 1 if any check failed.
"""
import argparse
import datetime
import math
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
sys.path.insert(0, os.path.join(ROOT, "build", "lcmtypes", "python"))
import lcm  # noqa: E402
from ftb import robot_status_t, sim_tick_t  # noqa: E402
from runlib import run_scenario  # noqa: E402

HEADING_LIMIT_DEG = 2.0
DIRS = {0: math.pi / 2, 1: 0.0, 2: -math.pi / 2, 3: math.pi}   # N E S W, world angle


def tour_of(path):
    """(start cell, start heading, commands, grid) from the scenario file (one robot, one grid string)."""
    text = open(path).read()
    cmds = re.search(r'grid:\s*"([FLRS]+)"', text).group(1)
    g = re.search(r"grid:\s*\{cols:\s*(\d+),\s*rows:\s*(\d+),\s*cell_mm:\s*(\d+),\s*origin_mm:\s*\[(\d+),\s*(\d+)\]",
                  text)
    cols, rows, cell, ox, oy = (int(v) for v in g.groups())
    st = re.search(r"start:\s*\{x_mm:\s*([-\d.]+),\s*y_mm:\s*([-\d.]+),\s*theta_deg:\s*([-\d.]+)\}", text)
    x, y, th = (float(v) for v in st.groups())
    col, row = int((x - ox) // cell), int((y - oy) // cell)
    heading = {90: 0, 0: 1, -90: 2, 270: 2, 180: 3, -180: 3}[int(round(th))]
    return (col, row, heading), cmds, (cols, rows, cell, ox, oy)


def expected(start, cmds):
    """Grid pose after each command."""
    col, row, h = start
    out = []
    for c in cmds:
        if c == "F":
            dc, dr = [(0, 1), (1, 0), (0, -1), (-1, 0)][h]
            col, row = col + dc, row + dr
        elif c == "R":
            h = (h + 1) % 4
        elif c == "L":
            h = (h + 3) % 4
        out.append((col, row, h))
    return out


def run_seed(scenario, seed, runs_dir):
    rc, _, err, run_dir, _ = run_scenario(scenario, "--seed", str(seed), runs_dir=runs_dir)
    if rc or not run_dir:
        sys.exit("exp_grid: seed %d failed:\n%s" % (seed, err))
    truth, status = {}, []
    for ev in lcm.EventLog(os.path.join(run_dir, "bus.lcmlog"), "r"):
        if ev.channel == "SIM_TICK":
            t = sim_tick_t.decode(ev.data)
            truth[t.utime] = (t.truth[0].x_mm, t.truth[0].y_mm, t.truth[0].theta_rad)
        elif ev.channel == "STATUS_R01":
            s = robot_status_t.decode(ev.data)
            status.append((s.utime, s.tasks_done))
    return truth, status


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", default="1-20")
    ap.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "grid_tour.yaml"))
    ap.add_argument("--out")
    a = ap.parse_args()
    lo, _, hi = a.seeds.partition("-")
    seeds = list(range(int(lo), int(hi or lo) + 1))
    out = a.out or os.path.join(ROOT, "runs", "exp-grid-" + datetime.datetime.now().strftime("%Y%m%d-%H%M%S"))
    os.makedirs(os.path.join(out, "runs"), exist_ok=True)
    start, cmds, (cols, rows, cell, ox, oy) = tour_of(a.scenario)
    plan = expected(start, cmds)
    print("grid experiment: %s, %d primitives (%d turns), %d seeds; turn limit %.1f deg"
          % (os.path.relpath(a.scenario), len(cmds), sum(c in "LR" for c in cmds), len(seeds), HEADING_LIMIT_DEG))
    print("  seed  end cell (true / commanded)   end offset [mm]   worst turn [deg]")
    failures, all_turns = 0, []
    for seed in seeds:
        truth, status = run_seed(a.scenario, seed, os.path.join(out, "runs"))
        last = truth[max(truth)]
        end_cell = (int((last[0] - ox) // cell), int((last[1] - oy) // cell))
        want = plan[-1][:2]
        cx, cy = ox + (want[0] + 0.5) * cell, oy + (want[1] + 0.5) * cell
        worst = 0.0
        for i, c in enumerate(cmds):
            if c not in "LR":
                continue
            done = [u for u, n in status if n >= i + 1]
            if not done:
                worst = float("inf")
                continue
            th = truth[min(done)][2]
            err = math.degrees(abs(math.atan2(math.sin(th - DIRS[plan[i][2]]), math.cos(th - DIRS[plan[i][2]]))))
            all_turns.append((seed, err))
            worst = max(worst, err)
        ok = end_cell == want and worst <= HEADING_LIMIT_DEG
        failures += not ok
        print("  %4d  %-12s / %-12s   %15.1f   %16.2f   %s" % (
            seed, end_cell, want, math.hypot(last[0] - cx, last[1] - cy), worst, "ok" if ok else "FAIL"))
    errs = [e for _, e in all_turns]
    print("%d of %d seeds ended in the commanded cell with every turn within %.1f deg; turns: %d, "
          "heading error mean %.2f, max %.2f deg" % (len(seeds) - failures, len(seeds), HEADING_LIMIT_DEG,
                                                      len(errs), sum(errs) / max(1, len(errs)), max(errs or [0])))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.plot([s for s, _ in all_turns], errs, "o", ms=4, alpha=0.6)
    ax.axhline(HEADING_LIMIT_DEG, color="red", ls="--", lw=1, label="limit %.0f deg" % HEADING_LIMIT_DEG)
    ax.set_xlabel("seed")
    ax.set_ylabel("true heading error after a turn [deg]")
    ax.set_title("grid tour: every turn of every seed")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "turns.png"), dpi=110)
    print("plot: %s" % os.path.relpath(os.path.join(out, "turns.png")))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()

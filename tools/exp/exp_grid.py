#!/usr/bin/env python3
"""Grid experiment (paper 003's arena): a 40-primitive tour of the 7 x 7
grid under paper 003's turn error, over many seeds, in two variants:

  camera  paper 003's way: no tags, the overhead camera in master mode is the
          position source (scenarios/grid_tour_camera.yaml); the camera
          process calibrates with the emulator's own intrinsics (an oracle;
          make bench-camera shows 1.3 mm rms self-calibrated against 0.3 mm)
  tags    paper 000's way: a tag under every cell, A2 + fix_at_entry
          (scenarios/grid_tour.yaml)
  camera-no-turn-error  the camera variant without the turn error, for
          reference

    build/venv/bin/python tools/exp/exp_grid.py [--seeds 1-20] [--variants camera,tags]
                                            [--calibration FILE] [--out DIR]

Both run with coarse 360-tick encoders, 1 % slip, unequal wheels and the
turn error N(0, 3 deg) per turn (docs/algorithms.md, paper 003; applied by the arena,
unseen by the encoders), and with the firmware calibrated as a user would:
tools/exp/calibrate.py (UMBmark under the same faults) runs first unless
--calibration names a file it wrote. For each seed it checks from the log:
  * after every F the robot's true position is inside the commanded cell (at
    the first status report that counts the F done), and it ends in the
    commanded cell: the seed passes if all of these hold;
  * after every turn (L or R) the true heading against the grid direction
    (printed: mean, max and how many within 2 deg; not part of the verdict,
    the paper states no turn accuracy).
Prints one line per seed and a summary per variant with the failing seeds;
writes turns.png (every turn's heading error, both variants) into --out.
Exit 1 if any seed of any variant failed.
"""
import argparse
import datetime
import math
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path[:0] = [os.path.join(ROOT, "tools", d) for d in ("launch", "log", "bench")]
sys.path.insert(0, os.path.join(ROOT, "build", "lcmtypes", "python"))
import lcm  # noqa: E402
from ftb import robot_status_t, sim_tick_t  # noqa: E402
from runlib import measured_run  # noqa: E402

HEADING_LIMIT_DEG = 2.0       # reported, not a verdict
VARIANTS = {   # name: (label, scenario, text replacements)
    "camera": ("camera master (oracle camera calibration), no tags", "grid_tour_camera.yaml", ()),
    "tags": ("tags at cell centres (A2 + fix_at_entry)", "grid_tour.yaml", ()),
    "camera-no-turn-error": ("camera master (oracle camera calibration), no tags, turn error off (reference)",
                             "grid_tour_camera.yaml",
                             (("turn_error_std_deg: 3", "turn_error_std_deg: 0"),)),
}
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
    run_dir, _ = measured_run(scenario, "--seed", str(seed), runs_dir=runs_dir)
    truth, status = {}, []
    for ev in lcm.EventLog(os.path.join(run_dir, "bus.lcmlog"), "r"):
        if ev.channel == "SIM_TICK":
            t = sim_tick_t.decode(ev.data)
            truth[t.utime] = (t.truth[0].x_mm, t.truth[0].y_mm, t.truth[0].theta_rad)
        elif ev.channel == "STATUS_R01":
            s = robot_status_t.decode(ev.data)
            status.append((s.utime, s.tasks_done))
    return truth, status


def calibration_line(args, out):
    """Run tools/exp/calibrate.py under the tour's faults into out (or read --calibration)."""
    path = args.calibration or os.path.join(out, "calibration.yaml")
    if not args.calibration:
        rc = subprocess.call([sys.executable, os.path.join(ROOT, "tools", "exp", "calibrate.py"), "--from",
                              os.path.join(ROOT, "scenarios", "grid_tour.yaml"), "--runs", "10", "--out", path])
        if rc:
            sys.exit("exp_grid: calibration failed (exit %d)" % rc)
    lines = [ln for ln in open(path)] if os.path.isfile(path) else []
    lines = [ln for ln in lines if ln.startswith("calibration:")]
    if len(lines) != 1:
        sys.exit("exp_grid: %s: expected a file with one `calibration:` line (make calibrate writes one)" % path)
    return lines[0]


def check_seed(scenario, seed, runs_dir, start, cmds, plan, grid):
    """(passed, end cell, commanded end cell, end offset mm, cells missed, turn errors deg)."""
    cols, rows, cell, ox, oy = grid
    truth, status = run_seed(scenario, seed, runs_dir)

    def cell_of(p):
        return (int((p[0] - ox) // cell), int((p[1] - oy) // cell))

    last = truth[max(truth)]
    want = plan[-1][:2]
    cx, cy = ox + (want[0] + 0.5) * cell, oy + (want[1] + 0.5) * cell
    missed, turns = 0, []
    for i, c in enumerate(cmds):
        done = [u for u, n in status if n >= i + 1]
        if not done:
            missed += c == "F"
            continue
        pose = truth[min(done)]
        if c == "F":
            missed += cell_of(pose) != plan[i][:2]
        elif c in "LR":
            d = pose[2] - DIRS[plan[i][2]]
            turns.append(math.degrees(abs(math.atan2(math.sin(d), math.cos(d)))))
    ok = cell_of(last) == want and missed == 0
    return ok, cell_of(last), want, math.hypot(last[0] - cx, last[1] - cy), missed, turns


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", default="1-20")
    ap.add_argument("--variants", default="camera,tags,camera-no-turn-error", help="comma list of " + ", ".join(VARIANTS))
    ap.add_argument("--calibration", help="a file tools/exp/calibrate.py wrote (default: calibrate first)")
    ap.add_argument("--out")
    a = ap.parse_args()
    lo, _, hi = a.seeds.partition("-")
    seeds = list(range(int(lo), int(hi or lo) + 1))
    variants = a.variants.split(",")
    if any(v not in VARIANTS for v in variants):
        sys.exit("exp_grid: --variants: expected a comma list of %s" % ", ".join(VARIANTS))
    out = a.out or os.path.join(ROOT, "runs", "exp-grid-" + datetime.datetime.now().strftime("%Y%m%d-%H%M%S"))
    os.makedirs(os.path.join(out, "runs"), exist_ok=True)
    calibration = calibration_line(a, out)
    any_failed, all_turns = False, {}
    for v in variants:
        label, name, edits = VARIANTS[v]
        text = open(os.path.join(ROOT, "scenarios", name)).read()
        for old, new in edits:
            if old not in text:
                sys.exit("exp_grid: scenarios/%s: no `%s` to change for variant %s" % (name, old, v))
            text = text.replace(old, new)
        scenario = os.path.join(out, v + ".yaml")
        with open(scenario, "w") as f:
            f.write(text + calibration)
        start, cmds, grid = tour_of(scenario)
        plan = expected(start, cmds)
        n_f = sum(c == "F" for c in cmds)
        print("grid experiment, %s: scenarios/%s%s, %d primitives (%d F, %d turns), %d seeds, firmware %s"
              % (label, name, "".join(" with " + new for _, new in edits), len(cmds), n_f, sum(c in "LR" for c in cmds), len(seeds), calibration.strip()))
        print("  seed  end cell (true / commanded)   end offset [mm]   F off their cell   worst turn [deg]")
        failing, turns = [], []
        for seed in seeds:
            ok, end, want, off, missed, t = check_seed(scenario, seed, os.path.join(out, "runs"), start, cmds,
                                                       plan, grid)
            turns += t
            if not ok:
                failing.append(seed)
            print("  %4d  %-12s / %-12s   %15.1f   %16d   %16.2f   %s" % (
                seed, end, want, off, missed, max(t or [0]), "ok" if ok else "FAIL"))
        all_turns[label] = turns
        any_failed |= bool(failing)
        print("%s: %d of %d seeds visited every commanded cell and ended in the commanded one; failing seeds: %s"
              % (label, len(seeds) - len(failing), len(seeds), ", ".join(map(str, failing)) or "none"))
        print("%s: true heading after a turn: %d turns, mean error %.2f deg, max %.2f deg, %d within %.0f deg"
              % (label, len(turns), sum(turns) / max(1, len(turns)), max(turns or [0]),
                 sum(e <= HEADING_LIMIT_DEG for e in turns), HEADING_LIMIT_DEG))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for label, errs in all_turns.items():
        ax.hist(errs, bins=30, range=(0, 10), alpha=0.5, label=label)
    ax.set_xlabel("true heading error after a turn [deg]")
    ax.set_ylabel("turns")
    ax.set_title("grid tour, turn error N(0, 3 deg) per turn, %d seeds" % len(seeds))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "turns.png"), dpi=110)
    print("plot: %s" % os.path.relpath(os.path.join(out, "turns.png")))
    sys.exit(1 if any_failed else 0)


if __name__ == "__main__":
    main()

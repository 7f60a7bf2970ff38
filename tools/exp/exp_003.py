#!/usr/bin/env python3
"""Paper 003's Drill (S003-1, scenarios/paper003_drill.yaml) over many seeds,
with the turn error N(0, 3 deg) per turn (the scenario's), camera pixel
noise raised to sigma 3 gray levels and 10 % of the camera frames dropped:

    build/venv/bin/python tools/exp/exp_003.py [--seeds 1-20] [--planners d1,multi] [--avr] [--out DIR]

--avr (make exp-003 AVR=1) runs every robot on its ATmega16A image (the
Spark V board, boards/sparkv.h) in simavr in lockstep, and prints each
robot's worst robot_step in cycles (the AVR lines of the run's stderr).

Per planner (d1: paper 003's path tracing, robots placed one after the other;
multi: the prioritised multi-robot planner, all at once) and seed it runs the
Drill in the arena, the command center planning from the camera alone, and
reads the verdict from summary.json (object on its corner cells, cell
conflicts, contacts) and the command center's drill: lines (commands,
makespan, D1 and BFS moves per robot, planned makespans of both planners).
Prints one line per seed, then per planner

    drill: K/N seeds, object in the corner

with the means, and every failure with its cause. Writes the figure of the
grid, the robots' true paths and the object's track (seed 1) into --out and
docs/img/paper003_drill.png. Exit 1 if a seed failed. Every number is ours:
paper 003 reports no quantitative result.
"""
import argparse
import datetime
import json
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path[:0] = [os.path.join(ROOT, "tools", d) for d in ("launch", "log", "bench")]
import grid_log  # noqa: E402
from runlib import finish, run_scenario  # noqa: E402

SCENARIO = os.path.join(ROOT, "scenarios", "paper003_drill.yaml")
FAULTS = "  noise_sigma: 3\n  drop_probability: 0.1\n"


def seeds_of(text):
    a, _, b = text.partition("-")
    return list(range(int(a), int(b or a) + 1))


def variant(out, planner, avr):
    with open(SCENARIO) as f:
        text = f.read()
    text = text.replace("  master: true\n", "  master: true\n" + FAULTS).replace("planner: d1", "planner: " + planner)
    if avr:   # every robot on the Spark V's ATmega16A image
        text, n = re.subn(r"^(  - \{id: \d+, )(start: )", r"\1firmware: atmega16, board: sparkv, \2", text, flags=re.M)
        if n != 3:
            sys.exit("exp_003: %s: expected 3 robot lines to put on the AVR, found %d" % (SCENARIO, n))
    path = os.path.join(out, "drill_%s%s.yaml" % (planner, "_avr" if avr else ""))
    with open(path, "w") as f:
        f.write(text)
    return path


def one(path, seed, out):
    rc, stdout, stderr, run_dir, s = run_scenario(path, "--seed", str(seed), runs_dir=out)
    err = stderr
    if run_dir and os.path.exists(os.path.join(run_dir, "stderr.txt")):
        err = open(os.path.join(run_dir, "stderr.txt")).read()
    r = {"seed": seed, "run_dir": run_dir, "ok": rc == 0 and s is not None and s["result"] == "ok"}
    m = re.search(r"drill: done at ([\d.]+) s: (\d+) commands \((\d+) heading trims\), makespan ([\d.]+) s", err)
    r["commands"], r["trims"], r["makespan_s"] = (int(m.group(2)), int(m.group(3)), float(m.group(4))) if m else \
        (None, None, None)
    r["moves"] = {k: (int(a), int(b)) for k, a, b in re.findall(r"drill: (R\d\d) d1_moves (-?\d+) bfs_moves (-?\d+)", err)}
    m = re.search(r"drill: planner (\w+) makespan (-?\d+) steps; (\w+) makespan (-?\d+) steps", err)
    r["planned"] = {m.group(1): int(m.group(2)), m.group(3): int(m.group(4))} if m else {}
    v = (s or {}).get("validator", {})
    r["cell_conflicts"] = v.get("cell_conflicts")
    r["contacts"] = (v.get("robot_robot_contacts"), v.get("robot_wall_contacts"))
    r["object_end"] = s["objects"][0]["end_mm"] if s and s.get("objects") else None
    # an AVR robot's line (sim/avrsim): "R01: AVR atmega16 (...) ...; robot_step: worst N cycles (x ms), ..."
    r["step_cycles"] = {k: (int(c), float(ms)) for k, c, ms in
                        re.findall(r"^(R\d\d): AVR .*robot_step: worst (\d+) cycles \(([\d.]+) ms\)", err, re.M)}
    why = re.search(r"drill: failed at .*", err)
    r["cause"] = None if r["ok"] else (why.group(0) if why else (s or {}).get("end_reason", "no summary (exit %d)" % rc))
    return r


def figure(run_dir, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    tr = grid_log.tracks(os.path.join(run_dir, "bus.lcmlog"))
    ox, oy, cell, n = 100, 100, 170, 7
    fig, ax = plt.subplots(figsize=(6, 6))
    for k in range(n + 1):
        ax.plot([ox, ox + n * cell], [oy + k * cell] * 2, color="0.85", lw=0.8)
        ax.plot([ox + k * cell] * 2, [oy, oy + n * cell], color="0.85", lw=0.8)
    ax.add_patch(plt.Rectangle((ox + 6 * cell + 35, oy + 35), 100, 100, color="0.6"))
    ax.text(ox + 6.5 * cell, oy + 0.5 * cell, "ref", ha="center", va="center", fontsize=8)
    colours = {"R01": "tab:blue", "R02": "tab:orange", "R03": "tab:green"}
    for key, pts in sorted(tr.items()):
        if key == "objects":
            continue
        ax.plot([p[1] for p in pts], [p[2] for p in pts], color=colours.get(key, "k"), lw=1.5, label=key + " (true path)")
        ax.plot(pts[0][1], pts[0][2], "o", color=colours.get(key, "k"))
    for oid, pts in tr["objects"].items():
        ax.plot([p[1] for p in pts], [p[2] for p in pts], "k--", lw=1.2, label="object centre")
        for p, style in ((pts[0], ":"), (pts[-1], "-")):
            ax.add_patch(plt.Rectangle((p[1] - 150, p[2] - 70), 300, 140, fill=False, ls=style, ec="k"))
    ax.add_patch(plt.Rectangle((ox, oy + 6 * cell), 2 * cell, cell, fill=False, ec="tab:red", lw=2,
                               label="goal cells (0..1, 6)"))
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title("Drill (S003-1 mirrored), ours: seed 1, D1, true tracks")
    ax.legend(loc="lower left", fontsize=7)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def mean(xs):
    xs = [x for x in xs if x is not None]
    return sum(xs) / len(xs) if xs else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], prog="exp_003")
    ap.add_argument("--seeds", default="1-20")
    ap.add_argument("--planners", default="d1,multi")
    ap.add_argument("--out", default=None)
    ap.add_argument("--avr", action="store_true", help="every robot on its ATmega16A (Spark V) image in simavr")
    a = ap.parse_args()
    out = a.out or os.path.join(ROOT, "runs", "exp003-" + datetime.datetime.now().strftime("%Y%m%d-%H%M%S"))
    os.makedirs(out, exist_ok=True)
    seeds, missed, first = seeds_of(a.seeds), [], {}
    print("Drill (S003-1 mirrored): turn error N(0, 3 deg) per turn, camera noise sigma 3, 10 %% frames dropped; "
          "%d seeds%s; every number ours (paper 003 reports none)"
          % (len(seeds), "; every robot on its ATmega16A image (Spark V) in simavr" if a.avr else ""))
    for planner in a.planners.split(","):
        path, res = variant(out, planner, a.avr), []
        print("\nplanner %s:" % planner)
        for seed in seeds:
            r = one(path, seed, out)
            res.append(r)
            if r["ok"] and planner not in first:
                first[planner] = r["run_dir"]
            print("  seed %2d: %s  commands %s (trims %s)  makespan %s s  cell conflicts %s  contacts rr/wall %s/%s  object end %s%s"
                  % (seed, "ok    " if r["ok"] else "FAILED", r["commands"], r["trims"], r["makespan_s"], r["cell_conflicts"],
                     r["contacts"][0], r["contacts"][1],
                     "(%.0f, %.0f) mm" % tuple(r["object_end"][:2]) if r["object_end"] else "-",
                     "" if r["ok"] else "  cause: " + str(r["cause"])))
            if a.avr:
                print("           robot_step worst: %s" % (", ".join("%s %d cycles (%.2f ms)" % (k, c, ms) for k, (c, ms)
                                                                  in sorted(r["step_cycles"].items())) or "none reported"))
                if len(r["step_cycles"]) != 3:
                    r["ok"], r["cause"] = False, "%d of 3 AVR robots reported robot_step" % len(r["step_cycles"])
        ok = [r for r in res if r["ok"]]
        print("drill: %d/%d seeds, object in the corner (planner %s)" % (len(ok), len(res), planner))
        print("  commands %.1f (heading trims %.1f), makespan %.2f s (mean of the seeds that succeeded; max %.2f s), cell conflicts %d in all, "
              "robot-robot contacts %d" % (mean([r["commands"] for r in ok]), mean([r["trims"] for r in ok]), mean([r["makespan_s"] for r in ok]),
                                          max([r["makespan_s"] for r in ok] or [float("nan")]),
                                          sum(r["cell_conflicts"] or 0 for r in res),
                                          sum(r["contacts"][0] or 0 for r in res)))
        if a.avr:
            worst = {}
            for r in res:
                for k, (c, ms) in r["step_cycles"].items():
                    worst[k] = max(worst.get(k, (0, 0.0)), (c, ms))
            print("  robot_step worst over the seeds: %s" % ", ".join("%s %d cycles (%.2f ms)" % (k, c, ms)
                                                                   for k, (c, ms) in sorted(worst.items())))
        if res and res[0]["moves"]:
            mv, pl = res[0]["moves"], res[0]["planned"]
            print("  moves to the role cells, D1 vs BFS: %s; planned makespan d1 %s steps, multi %s steps"
                  % (", ".join("%s %d/%d" % (k, v[0], v[1]) for k, v in sorted(mv.items())), pl.get("d1"), pl.get("multi")))
        for r in res:
            if not r["ok"]:
                missed.append("planner %s seed %d: %s" % (planner, r["seed"], r["cause"]))
        with open(os.path.join(out, "results_%s.json" % planner), "w") as f:
            json.dump(res, f, indent=1)
    print("\nD1 against BFS on 1000 random grids: make bench-planner (docs/paper003.md)")
    figures = []
    if first:
        figure(first.get("d1") or next(iter(first.values())), os.path.join(out, "drill.png"))
        figures = [("drill.png", "paper003_drill.png")]
    sys.exit(finish(out, missed, "003", figures))


if __name__ == "__main__":
    main()

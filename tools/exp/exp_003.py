#!/usr/bin/env python3
"""Paper 003's Drill (S003-1, scenarios/paper003_drill.yaml) over many seeds,
with the turn error N(0, 3 deg) per turn (the scenario's), camera pixel
noise raised to sigma 3 gray levels and 10 % of the camera frames dropped:

    build/venv/bin/python tools/exp/exp_003.py [--seeds 1-20] [--planners d1,multi] [--avr | --mqtt] [--no-oracle]
                                               [--no-paper] [--out DIR]

The camera calibrates itself (sim/camera/selfcal.h: chessboard views, the
board on the floor at measured places, the marker height as measured), as
the scenario says by default; beside the planners' results one line runs
the same seeds with planner d1 on the oracle calibration (camera.calibration:
oracle, the renderer's own intrinsics), labelled so, for comparison only
(--no-oracle leaves it out). Then one line runs the same seeds with planner
d1 on paper 003's own method (camera.method: paper, host/tracker/tracker.h
TRK_METHOD_PAPER: the marker's bounding-box centre in pixels, p_cell and the
cell from the reference square, heading from that centre toward the dot; no
camera model, so no parallax correction: make bench-camera's third line),
labelled so, with the camera's error against the truth per seed
(grid_log.robot_errors: rms and worst of the robots' poses within half a
cell of their own robot, the heading error's median, the poses farther off,
i.e. a wrong robot named); whatever it gives, its
Drill failures are listed but do not set the exit status (a run whose
camera does not say it used that method does; --no-paper leaves it out).

--mqtt (make exp-003 MQTT=1) runs paper003_drill_mqtt.yaml instead: the
three ATmega16A images in simavr, each UART behind its relay, through the
run's Mosquitto broker and the MQTT bridge (docs/mqtt.md), on the wall clock
(about a minute a seed), and prints per seed the command-to-motion latency
through the chain (median, worst) and the messages per topic.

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
grid, the robots' true paths and the object's track (seed 1) into --out
(docs/img/paper003_drill.png only with DOCS_IMG=1, make docs-img), and
results.json (the table make report reads). Exit 1 if a seed failed. Every number is ours:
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
sys.path.insert(0, os.path.join(ROOT, "tools", "exp"))
import chain_log  # noqa: E402  (tools/log/chain_log.py)
import grid_log  # noqa: E402
import results  # noqa: E402
from runlib import finish, run_scenario  # noqa: E402

SCENARIO = os.path.join(ROOT, "scenarios", "paper003_drill.yaml")
SCENARIO_MQTT = os.path.join(ROOT, "scenarios", "paper003_drill_mqtt.yaml")
FAULTS = "  noise_sigma: 3\n  drop_probability: 0.1\n"


def seeds_of(text):
    a, _, b = text.partition("-")
    return list(range(int(a), int(b or a) + 1))


def variant(out, planner, avr, oracle=False, mqtt=False, paper=False):
    with open(SCENARIO_MQTT if mqtt else SCENARIO) as f:
        text = f.read()
    text = text.replace("  master: true\n", "  master: true\n" + FAULTS).replace("planner: d1", "planner: " + planner)
    if oracle:   # the renderer's own intrinsics: the labelled comparison
        text = text.replace("\ncamera:\n", "\ncamera:\n  calibration: oracle\n", 1)
    if paper:   # paper 003's own method: the labelled line
        text = text.replace("\ncamera:\n", "\ncamera:\n  method: paper\n", 1)
    if avr:   # every robot on the Spark V's ATmega16A image
        text, n = re.subn(r"^(  - \{id: \d+, )(start: )", r"\1firmware: atmega16, board: sparkv, \2", text, flags=re.M)
        if n != 3:
            sys.exit("exp_003: %s: expected 3 robot lines to put on the AVR, found %d" % (SCENARIO, n))
    path = os.path.join(out, "drill_%s%s%s.yaml" % (planner, "_mqtt" if mqtt else "_avr" if avr else "",
                                                    "_oracle" if oracle else "_paper" if paper else ""))
    with open(path, "w") as f:
        f.write(text)
    return path


def one(path, seed, out, mqtt=False, cam_error=False):
    rc, stdout, stderr, run_dir, s = run_scenario(path, "--seed", str(seed), *(["--speed", "1"] if mqtt else []),
                                                  runs_dir=out)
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
    r["chain"] = None
    if mqtt and run_dir and s and s.get("mqtt"):   # the Wi-Fi chain: latency and messages per topic
        lat = sorted(x * 1e3 for v in chain_log.latencies(os.path.join(run_dir, "bus.lcmlog"),
                                                          [1, 2, 3]).values() for x in v)
        t = s["mqtt"]["topics"]
        r["chain"] = {"n": len(lat), "median_ms": lat[len(lat) // 2] if lat else None, "worst_ms": lat[-1] if lat else None,
                      "up": sum(v["messages"] for k, v in t.items() if k.endswith(("/status", "/radio"))),
                      "down": sum(v["messages"] for k, v in t.items() if k.endswith(("/task", "/pose_fix", "/peers"))),
                      "bad": sum(v["bad"] for v in t.values())}
    r["camera"] = None
    if cam_error and run_dir and os.path.exists(os.path.join(run_dir, "bus.lcmlog")):   # the robots' poses against the truth
        got = grid_log.robot_errors(os.path.join(run_dir, "bus.lcmlog"), far_mm=85.0)
        rob = list(got["robots"].values())
        n = sum(v["poses"] for v in rob)
        r["camera"] = {"rms_mm": (sum(v["rms_mm"] ** 2 * v["poses"] for v in rob) / n) ** 0.5 if n else None,
                       "worst_mm": max([v["worst_mm"] for v in rob] or [None]),
                       "heading_median_deg": sorted(v["heading_median_deg"] for v in rob)[len(rob) // 2] if rob else None,
                       "poses": n, "far": got["far"]}
    said = re.search(r"^camera: ((method paper|calibration \w+).*)", err, re.M)   # the camera names its method
    r["method_line"] = said.group(1) if said else None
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
    ap.add_argument("--mqtt", action="store_true", help="over paper 003's Wi-Fi chain (paper003_drill_mqtt.yaml, wall clock)")
    ap.add_argument("--no-oracle", action="store_true",
                    help="leave out the labelled line on the oracle calibration (planner d1)")
    ap.add_argument("--no-paper", action="store_true",
                    help="leave out the labelled line on paper 003's own method (camera.method: paper, planner d1)")
    a = ap.parse_args()
    out = a.out or os.path.join(ROOT, "runs", "exp003-" + datetime.datetime.now().strftime("%Y%m%d-%H%M%S"))
    os.makedirs(out, exist_ok=True)
    seeds, missed, first = seeds_of(a.seeds), [], {}
    res_doc = results.Results("003", "Grid path tracing (D1) and the Drill (S003-1)")
    res_doc.note("Paper 003 reports no quantitative result: every figure is ours, judged against our bars "
                 "(docs/paper003.md): the object on its corner cells in every seed, no cell conflict, no contact.")
    conditions = ("S003-1 mirrored (ours), turn error N(0, 3 deg) per turn, camera noise sigma 3, 10 %% frames "
                  "dropped (ours); %d seeds%s" % (len(seeds), "; ATmega16A images in simavr" if a.avr else ""))
    print("Drill (S003-1 mirrored): turn error N(0, 3 deg) per turn, camera noise sigma 3, 10 %% frames dropped; "
          "%d seeds%s; every number ours (paper 003 reports none)"
          % (len(seeds), "; over the Wi-Fi chain (MQTT, relays, simavr), wall clock" if a.mqtt else
             "; every robot on its ATmega16A image (Spark V) in simavr" if a.avr else ""))
    runs = [(p, p, False, False) for p in a.planners.split(",")] + \
        ([] if a.no_oracle else [("d1-oracle", "d1", True, False)]) + ([] if a.no_paper else [("d1-paper", "d1", False, True)])
    for label, planner, oracle, paper in runs:
        path, res = variant(out, planner, a.avr, oracle, a.mqtt, paper), []
        camera = "ORACLE calibration" if oracle else "PAPER 003's method" if paper else "self-calibrated camera"
        print("\nplanner %s%s:" % (planner, ", ORACLE calibration (the renderer's own intrinsics; for comparison, "
                                               "not a result)" if oracle else
                                   ", PAPER 003's method (bounding-box centre, reference square; camera.method: paper)"
                                   if paper else ", self-calibrated camera"))
        for seed in seeds:
            r = one(path, seed, out, a.mqtt, cam_error=paper)
            res.append(r)
            if r["ok"] and label not in first and not oracle:
                first[label] = r["run_dir"]
            print("  seed %2d: %s  commands %s (trims %s)  makespan %s s  cell conflicts %s  contacts rr/wall %s/%s  object end %s%s"
                  % (seed, "ok    " if r["ok"] else "FAILED", r["commands"], r["trims"], r["makespan_s"], r["cell_conflicts"],
                     r["contacts"][0], r["contacts"][1],
                     "(%.0f, %.0f) mm" % tuple(r["object_end"][:2]) if r["object_end"] else "-",
                     "" if r["ok"] else "  cause: " + str(r["cause"])))
            if paper:
                c = r["camera"]
                print("           camera (%s): robots' poses within 85 mm of their robot %s, rms %s mm, worst %s mm, "
                      "heading error median %s deg (the robots' middle one); farther off %s"
                      % ((r["method_line"] or "NO method line on stderr")[:12], c and c["poses"],
                         c and c["rms_mm"] is not None and "%.1f" % c["rms_mm"],
                         c and c["worst_mm"] is not None and "%.1f" % c["worst_mm"],
                         c and c["heading_median_deg"] is not None and "%.1f" % c["heading_median_deg"], c and c["far"]))
                if not (r["method_line"] or "").startswith("method paper"):   # a defect of ours: a missed bar
                    r["ok"], r["cause"], r["wrong_method"] = False, "the camera did not say it used paper 003's method", True
            if r["chain"]:
                c = r["chain"]
                print("           chain: command to motion median %s ms, worst %s ms (%d commands); %d frames up, %d down, "
                      "%d bad" % (c["median_ms"] and "%.1f" % c["median_ms"], c["worst_ms"] and "%.1f" % c["worst_ms"],
                                  c["n"], c["up"], c["down"], c["bad"]))
            if a.avr or a.mqtt:
                print("           robot_step worst: %s" % (", ".join("%s %d cycles (%.2f ms)" % (k, c, ms) for k, (c, ms)
                                                                  in sorted(r["step_cycles"].items())) or "none reported"))
                if len(r["step_cycles"]) != 3:
                    r["ok"], r["cause"] = False, "%d of 3 AVR robots reported robot_step" % len(r["step_cycles"])
        ok = [r for r in res if r["ok"]]
        print("drill: %d/%d seeds, object in the corner (planner %s, %s)" % (len(ok), len(res), planner, camera))
        print("  commands %.1f (heading trims %.1f), makespan %.2f s (mean of the seeds that succeeded; max %.2f s), cell conflicts %d in all, "
              "robot-robot contacts %d" % (mean([r["commands"] for r in ok]), mean([r["trims"] for r in ok]), mean([r["makespan_s"] for r in ok]),
                                          max([r["makespan_s"] for r in ok] or [float("nan")]),
                                          sum(r["cell_conflicts"] or 0 for r in res),
                                          sum(r["contacts"][0] or 0 for r in res)))
        if a.avr or a.mqtt:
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
        if paper:
            cams = [r["camera"] for r in res if r["camera"] and r["camera"]["poses"]]
            n = sum(c["poses"] for c in cams)
            print("  camera error over the seeds, robots' poses within 85 mm of their robot: rms %s mm, worst %s mm, "
                  "heading error median %s deg (seeds' middle); %d of %d poses farther off"
                  % (n and "%.1f" % (sum(c["rms_mm"] ** 2 * c["poses"] for c in cams) / n) ** 0.5,
                     cams and "%.1f" % max(c["worst_mm"] for c in cams),
                     cams and "%.1f" % sorted(c["heading_median_deg"] for c in cams)[len(cams) // 2],
                     sum(c["far"] for c in cams), n + sum(c["far"] for c in cams)))
        for r in res:
            if not r["ok"] and paper and not r.get("wrong_method"):
                print("  paper 003's method, seed %d failed (reported, not a missed bar of ours): %s" % (r["seed"], r["cause"]))
            elif not r["ok"]:
                missed.append("planner %s seed %d: %s" % (label, r["seed"], r["cause"]))
        t = res_doc.table("The Drill, planner %s%s" % (planner, ", oracle calibration (labelled, for comparison)" if oracle else ""), conditions)
        dev = ("planner multi is ours" if planner != "d1" else "robots placed one after the other (our reading of D1)") + \
            ("; the renderer's own intrinsics (ours)" if oracle else "")
        t.row("seeds with the object on its corner cells", None, "%d/%d" % (len(ok), len(res)), "", dev,
              "held (our bar: every seed)" if len(ok) == len(res) else "missed (our bar: every seed)")
        conflicts = sum(r["cell_conflicts"] or 0 for r in res)
        t.row("cell conflicts, all seeds", None, conflicts, "", "", "held (our bar: 0)" if not conflicts
              else "missed (our bar: 0)")
        rr = sum(r["contacts"][0] or 0 for r in res)
        t.row("robot-robot contacts, all seeds", None, rr, "", "", "held (our bar: 0)" if not rr else "missed (our bar: 0)")
        t.row("commands per Drill (mean of the seeds done)", None, round(mean([r["commands"] for r in ok]), 1))
        t.row("makespan [s] (mean of the seeds done)", None, round(mean([r["makespan_s"] for r in ok]), 2))
        for r in res:
            if r["run_dir"] and os.path.exists(os.path.join(r["run_dir"], "summary.json")):
                with open(os.path.join(r["run_dir"], "summary.json")) as f:
                    res_doc.hash("%s seed %d" % (label, r["seed"]), json.load(f).get("truth_hash"))
        with open(os.path.join(out, "results_%s.json" % label), "w") as f:
            json.dump(res, f, indent=1)
    print("\nD1 against BFS on 1000 random grids: make bench-planner (docs/paper003.md)")
    figures = []
    if first:
        figure(first.get("d1") or next(iter(first.values())), os.path.join(out, "drill.png"))
        figures = [("drill.png", "paper003_drill.png")]
        res_doc.figure("drill.png", "The Drill, seed 1: the grid, the robots' true paths and the object's track")
    res_doc.write(out)
    sys.exit(finish(out, missed, "003", figures))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Plots of one run, written into its folder:

    build/venv/bin/python tools/log/plot_run.py runs/<run>

  path.png   true path (from SIM_TICK ground truth; wide and pale, a circle
             at its start, a square at its end, arrows along it for the
             direction) and the firmware's own estimate (from STATUS_Rnn;
             thin, dark, dashed, on top) of every robot, with the scenario's
             obstacles (gray) and each pushable object at its start (dashed)
             and end (solid; true poses from SIM_TICK.objects[])
  error.png  each robot's position error |estimate - truth| over time, at
             the times of its status reports; tag reads marked (and named in
             the title) when the scenario has tags

The estimate a robot reports at time t was computed from the sensors of
the tick starting at t, whose SIM_TICK carries the truth at that same t, so
the two are compared at exactly the same instant. Returns also the series
(for tools that want numbers): see error_series().
"""
import math
import struct
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "build", "lcmtypes", "python"))

import lcm  # noqa: E402
from ftb import robot_status_t, sim_tick_t  # noqa: E402


def read_run(log_path, objects=None):
    """truth[id] = {utime: (x, y, th)}, est[id] = [(utime, x, y, th)], reads[id] = [(utime, tag)];
    objects (a dict, if given) gets {object id: (x, y, th)} of the last SIM_TICK."""
    truth, est, reads = {}, {}, {}
    bad = 0
    for ev in lcm.EventLog(log_path, "r"):
        try:
            if ev.channel == "SIM_TICK":
                m = sim_tick_t.decode(ev.data)
                for t in m.truth:
                    truth.setdefault(t.robot_id, {})[m.utime] = (t.x_mm, t.y_mm, t.theta_rad)
                if objects is not None and m.tick >= 0:
                    for o in m.objects:
                        objects[o.object_id] = (o.x_mm, o.y_mm, o.theta_rad)
                for s in m.robots:
                    if s.rfid_tag_id:
                        reads.setdefault(s.robot_id, []).append((s.rfid_read_utime, s.rfid_tag_id))
            elif ev.channel.startswith("STATUS_R"):
                m = robot_status_t.decode(ev.data)
                est.setdefault(m.robot_id, []).append((m.utime, m.x_mm, m.y_mm, m.theta_rad))
        except (ValueError, struct.error):   # another type on our channel: skip it, as the processes do
            bad += 1
    if bad:
        print("plot_run: %s: skipped %d messages that did not decode" % (log_path, bad), file=sys.stderr)
    return truth, est, reads


def world_of(run):
    """The run's scenario as the C loader reads it (scenario-check --json), or None."""
    import json
    import subprocess
    check = os.path.join(ROOT, "build", "bin", "scenario-check")
    p = subprocess.run([check, "--json", os.path.join(run, "scenario.yaml")], capture_output=True, text=True)
    return json.loads(p.stdout) if p.returncode == 0 else None


def box_corners(x, y, th, length, width):
    """Corners [(x, y)] of a length x width rectangle centred at (x, y), its length along th."""
    c, s = math.cos(th), math.sin(th)
    return [(x + c * u - s * v, y + s * u + c * v)
            for u, v in ((length / 2, width / 2), (-length / 2, width / 2), (-length / 2, -width / 2),
                         (length / 2, -width / 2))]


def draw_world(ax, world, objects_end):
    """Obstacles filled gray; objects dashed at their start, solid at their end. Returns (obstacles, objects)."""
    from matplotlib.patches import Circle, Polygon
    for o in world.get("obstacles", []):
        if o["kind"] == "cylinder":
            ax.add_patch(Circle((o["x_mm"], o["y_mm"]), o["radius_mm"], color="0.55"))
        else:
            ax.add_patch(Polygon(box_corners(o["x_mm"], o["y_mm"], o["theta_rad"], o["length_mm"], o["width_mm"]),
                                 closed=True, color="0.55"))
    for k, o in enumerate(world.get("objects", []), 1):
        ax.add_patch(Polygon(box_corners(o["x_mm"], o["y_mm"], o["theta_rad"], o["length_mm"], o["width_mm"]),
                             closed=True, fill=False, ls="--", ec="0.3"))
        if k in objects_end:
            x, y, th = objects_end[k]
            ax.add_patch(Polygon(box_corners(x, y, th, o["length_mm"], o["width_mm"]), closed=True, fill=False,
                                 ec="0.1", label="%s (start dashed, end solid)" % o["name"]))
    return len(world.get("obstacles", [])), len(world.get("objects", []))


def error_series(truth, est):
    """{id: [(t_s, position error mm, heading error deg)]} at each status time."""
    out = {}
    for rid, rows in est.items():
        tr = truth.get(rid, {})
        series = []
        for utime, x, y, th in rows:
            if utime in tr:
                tx, ty, tth = tr[utime]
                dth = math.degrees(math.atan2(math.sin(th - tth), math.cos(th - tth)))
                series.append((utime * 1e-6, math.hypot(x - tx, y - ty), dth))
        out[rid] = series
    return out


def main():
    import argparse
    ap = argparse.ArgumentParser(prog="plot_run.py", description=__doc__.split("\n\n")[0],
                                 epilog="Writes path.png and error.png into RUN_FOLDER (tools/launch/run.py does after each run).")
    ap.add_argument("run", metavar="RUN_FOLDER", help="a run folder, runs/<run>")
    run = ap.parse_args().run
    log = os.path.join(run, "bus.lcmlog")
    objects_end = {}
    try:
        truth, est, reads = read_run(log, objects_end)
    except (IOError, OSError) as e:
        sys.exit("plot_run: %s: %s" % (log, e))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 7))
    world = world_of(run)
    drawn = draw_world(ax, world, objects_end) if world else (0, 0)
    for rid in sorted(truth):
        tr = [truth[rid][u] for u in sorted(truth[rid])]
        line, = ax.plot([p[0] for p in tr], [p[1] for p in tr], lw=2.5, alpha=0.45, label="R%02d true" % rid)
        c = line.get_color()
        e = est.get(rid, [])
        # the estimate drawn on top, thin, dark and dashed, so it shows where it lies on the truth
        ax.plot([p[1] for p in e], [p[2] for p in e], ls=(0, (4, 2)), lw=1.0, color="black", alpha=0.8, zorder=4,
                label="estimate (each robot's own)" if rid == min(truth) else None)
        ax.plot(tr[0][0], tr[0][1], "o", color=c, ms=7, zorder=5, label="start" if rid == min(truth) else None)
        ax.plot(tr[-1][0], tr[-1][1], "s", color=c, ms=7, mec="black", zorder=5,
                label="end" if rid == min(truth) else None)
        # the direction of travel: an arrow at 1/8, 3/8, 5/8 and 7/8 of the path's length
        along = [0.0]
        for p0, p1 in zip(tr, tr[1:]):
            along.append(along[-1] + math.hypot(p1[0] - p0[0], p1[1] - p0[1]))
        for frac in (0.125, 0.375, 0.625, 0.875):
            if along[-1] < 1.0:
                break
            k = next(i for i, a_ in enumerate(along) if a_ >= frac * along[-1])
            j = next((i for i in range(k, len(tr)) if along[i] - along[k] >= 20.0), None)
            if j is not None:
                ax.annotate("", xy=(tr[j][0], tr[j][1]), xytext=(tr[k][0], tr[k][1]), zorder=5,
                            arrowprops=dict(arrowstyle="-|>", color=c, lw=1.5, mutation_scale=16))
    path_drawn = drawn_on_path(ax)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title("%s: true path and odometric estimate" % os.path.basename(os.path.normpath(run)))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(run, "path.png"), dpi=110)

    series = error_series(truth, est)
    fig, ax = plt.subplots(figsize=(8, 4))
    for rid in sorted(series):
        s = series[rid]
        line, = ax.plot([p[0] for p in s], [p[1] for p in s], lw=1, label="R%02d" % rid)
        for utime, _ in reads.get(rid, []):
            ax.axvline(utime * 1e-6, color=line.get_color(), alpha=0.15, lw=0.8)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("position error [mm]")
    has_tags = bool(world and (world.get("rfid") or {}).get("tags"))
    ax.set_title("odometric position error" + (" (faint lines: RFID reads)" if has_tags else ""))
    n_reads = sum(len(reads.get(rid, [])) for rid in series)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(run, "error.png"), dpi=110)
    print("plots: %s (%d obstacles, %d objects), %s" % (os.path.join(run, "path.png"), drawn[0], drawn[1],
                                                         os.path.join(run, "error.png")))
    print("path.png: %s" % path_drawn)
    print("error.png: title '%s', %d RFID reads marked" % (ax.get_title(), n_reads))


def drawn_on_path(ax):
    """What the path plot holds, counted from its artists: the truths (wide, pale), the estimates (dashed) and
    whether every one lies above every truth, the start circles, end squares and direction arrows."""
    lines = ax.get_lines()
    truths = [ln for ln in lines if ln.get_linewidth() >= 2 and ln.get_marker() in ("None", "", None)]
    ests = [ln for ln in lines if ln.get_linestyle() not in ("-", "solid") and ln.get_marker() in ("None", "", None)]
    starts = [ln for ln in lines if ln.get_marker() == "o"]
    ends = [ln for ln in lines if ln.get_marker() == "s"]
    arrows = [t for t in ax.texts if getattr(t, "arrow_patch", None) is not None]
    above = bool(ests) and min(e.get_zorder() for e in ests) > max((t.get_zorder() for t in truths), default=0) and \
        max(e.get_linewidth() for e in ests) < min((t.get_linewidth() for t in truths), default=99)
    return "%d truths, %d estimates (dashed, %s), %d starts (o), %d ends (s), %d direction arrows" % (
        len(truths), len(ests), "thinner and above the truths" if above else "NOT above the truths",
        len(starts), len(ends), len(arrows))


if __name__ == "__main__":
    main()

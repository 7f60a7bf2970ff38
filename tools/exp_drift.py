#!/usr/bin/env python3
"""Drift experiment (issue 3): odometric position error with and without
RFID tags, one PNG with both curves and a table over seeds.

    build/venv/bin/python tools/exp_drift.py [--seeds 1,2,3] [--out DIR]

Runs scenarios/drift_no_tags.yaml and scenarios/drift_tags.yaml through the
launcher at SPEED=max for each seed, reads each run's log, and compares the
firmware's estimate with the truth at every status report. Writes
drift.png (the first seed's two error curves, with r and r + 2 cm) into
--out (default runs/exp-drift-<time>/) and prints, per seed, the largest
error of each run. Exit 1 if a run with tags ever reached r + 2 cm.
"""
import argparse
import datetime
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import plot_run  # noqa: E402
from runlib import run_scenario  # noqa: E402

RADIUS_MM = 30.0          # rfid.radius_mm of scenarios/drift_tags.yaml
BOUND_MM = RADIUS_MM + 20.0


def run(scenario, seed, runs_dir):
    rc, _, err, run_dir, _ = run_scenario(scenario, "--seed", str(seed), runs_dir=runs_dir)
    if rc or not run_dir:
        sys.exit("exp_drift: %s seed %d failed:\n%s" % (scenario, seed, err))
    truth, est, reads = plot_run.read_run(os.path.join(run_dir, "bus.lcmlog"))
    series = plot_run.error_series(truth, est)[1]
    return series, len(reads.get(1, []))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", default="3,1,2,4,5,6,7,8", help="comma list; the first is plotted")
    ap.add_argument("--out", help="output folder (default runs/exp-drift-<time>)")
    a = ap.parse_args()
    seeds = [int(s) for s in a.seeds.split(",")]
    out = a.out or os.path.join(ROOT, "runs", "exp-drift-" + datetime.datetime.now().strftime("%Y%m%d-%H%M%S"))
    runs_dir = os.path.join(out, "runs")
    os.makedirs(runs_dir, exist_ok=True)

    print("drift experiment: r = %.0f mm, bound r + 2 cm = %.0f mm; largest position error of the estimate"
          % (RADIUS_MM, BOUND_MM))
    print("  seed   no tags [mm]   with tags [mm]   tag reads   with tags below bound")
    first = None
    worst = 0.0
    for seed in seeds:
        no, _ = run(os.path.join(ROOT, "scenarios", "drift_no_tags.yaml"), seed, runs_dir)
        yes, reads = run(os.path.join(ROOT, "scenarios", "drift_tags.yaml"), seed, runs_dir)
        m_no, m_yes = max(e for _, e, _ in no), max(e for _, e, _ in yes)
        worst = max(worst, m_yes)
        print("  %4d   %12.1f   %14.1f   %9d   %s" % (seed, m_no, m_yes, reads, "yes" if m_yes < BOUND_MM else "NO"))
        if first is None:
            first = (seed, no, yes)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    seed, no, yes = first
    fig, ax = plt.subplots(figsize=(9, 4.5))
    ax.plot([t for t, _, _ in no], [e for _, e, _ in no], lw=1, label="no tags")
    ax.plot([t for t, _, _ in yes], [e for _, e, _ in yes], lw=1, label="tags every 30 cm (A2)")
    ax.axhline(RADIUS_MM, color="gray", ls=":", lw=1, label="r = %.0f mm" % RADIUS_MM)
    ax.axhline(BOUND_MM, color="red", ls="--", lw=1, label="r + 2 cm")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("position error of the estimate [mm]")
    ax.set_title("drift: 1.2 %% wheel error, 1 %% slip, 5 mm pushes (seed %d)" % seed)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    png = os.path.join(out, "drift.png")
    fig.savefig(png, dpi=110)
    print("plot: %s" % os.path.relpath(png))
    print("worst with tags over %d seeds: %.1f mm (bound %.0f mm)" % (len(seeds), worst, BOUND_MM))
    sys.exit(0 if worst < BOUND_MM else 1)


if __name__ == "__main__":
    main()

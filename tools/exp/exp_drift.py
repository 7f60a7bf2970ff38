#!/usr/bin/env python3
"""Drift experiment (paper 000, A2): odometric position error with and
without RFID tags, under paper 000's stated faults, one PNG with both curves
and a table over seeds.

    build/venv/bin/python tools/exp/exp_drift.py [--seeds 3,1,2] [--calibration FILE] [--out DIR]

First calibrates the robot as a user would (tools/exp/calibrate.py: UMBmark
squares under the same faults, end poses "measured by tape") unless
--calibration gives a file it wrote; then runs scenarios/drift_no_tags.yaml
and scenarios/drift_tags.yaml (A2 + fix_at_entry), and the latter again with
our heading_fix extension, all with that calibration, through the launcher at
SPEED=max for each seed, reads each run's log, and compares the firmware's
estimate with the truth at every status report. Writes drift.png (the first
seed's three error curves, with r and r + 2 cm) into --out (default
runs/exp-drift-<time>/) and prints, per seed, the largest error of each run,
and which seeds fail. Exit 1 if a run with tags (either line) reached r + 2 cm
for any seed.
"""
import argparse
import datetime
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path[:0] = [os.path.join(ROOT, "tools", d) for d in ("launch", "log", "bench")]
import plot_run  # noqa: E402
from runlib import measured_run  # noqa: E402

RADIUS_MM = 30.0          # rfid.radius_mm of scenarios/drift_tags.yaml
BOUND_MM = RADIUS_MM + 20.0


def with_calibration(scenario, calibration_text, out):
    """The scenario as run: its text with the calibration section, written into out."""
    path = os.path.join(out, os.path.basename(scenario))
    with open(path, "w") as f:
        f.write(open(scenario).read() + calibration_text)
    return path


def calibrate(args, out):
    """Run tools/exp/calibrate.py into out (or read --calibration); the `calibration:` line."""
    path = args.calibration or os.path.join(out, "calibration.yaml")
    if not args.calibration:
        rc = subprocess.call([sys.executable, os.path.join(ROOT, "tools", "exp", "calibrate.py"), "--from",
                              os.path.join(ROOT, "scenarios", "drift_tags.yaml"), "--out", path])
        if rc:
            sys.exit("exp_drift: calibration failed (exit %d)" % rc)
    if not os.path.isfile(path):
        sys.exit("exp_drift: %s: no such calibration file (make calibrate writes one)" % path)
    lines = [ln for ln in open(path) if ln.startswith("calibration:")]
    if len(lines) != 1:
        sys.exit("exp_drift: %s: expected one `calibration:` line" % path)
    return lines[0]


def method_label(scenario):
    """What the firmware runs with tags, from the scenario's rfid flags."""
    text = open(scenario).read()
    label = "A2"
    for flag in ("fix_at_entry", "heading_fix"):
        if re.search(r"^\s+%s:\s*true" % flag, text, re.M):
            label += " + " + flag
    return label


def run(scenario, seed, runs_dir):
    run_dir, _ = measured_run(scenario, "--seed", str(seed), runs_dir=runs_dir)
    truth, est, reads = plot_run.read_run(os.path.join(run_dir, "bus.lcmlog"))
    series = plot_run.error_series(truth, est)[1]
    return series, len(reads.get(1, []))


def with_heading_fix(scenario):
    """The tags scenario with our heading_fix extension on, written beside it."""
    text = open(scenario).read()
    on = re.sub(r"^(\s+)fix_at_entry: true$", r"\g<0>\n\1heading_fix: true", text, count=1, flags=re.M)
    if on == text:
        sys.exit("exp_drift: %s: no `fix_at_entry: true` line to add heading_fix after" % scenario)
    path = scenario.replace(".yaml", "_heading_fix.yaml")
    with open(path, "w") as f:
        f.write(on)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", default="3,1,2,4,5,6,7,8", help="comma list; the first is plotted")
    ap.add_argument("--out", help="output folder (default runs/exp-drift-<time>)")
    ap.add_argument("--calibration", help="a file tools/exp/calibrate.py wrote (default: calibrate first)")
    ap.add_argument("--bus", action="store_true", help="run the processes on LCM (tools/launch/run.py without --in-process; the same truth hashes, slower)")
    a = ap.parse_args()
    import runlib  # noqa: E402
    runlib.IN_PROCESS = not a.bus   # in one process (tools/launch/run.py --in-process) unless --bus
    seeds = [int(s) for s in a.seeds.split(",")]
    out = a.out or os.path.join(ROOT, "runs", "exp-drift-" + datetime.datetime.now().strftime("%Y%m%d-%H%M%S"))
    runs_dir = os.path.join(out, "runs")
    os.makedirs(runs_dir, exist_ok=True)
    calibration = calibrate(a, out)
    no_tags = with_calibration(os.path.join(ROOT, "scenarios", "drift_no_tags.yaml"), calibration, out)
    tags = with_calibration(os.path.join(ROOT, "scenarios", "drift_tags.yaml"), calibration, out)
    lines = [("no tags", no_tags, False)]
    for scenario in (tags, with_heading_fix(tags)):
        lines.append(("tags every 30 cm, %s" % method_label(scenario), scenario, True))

    print("drift experiment: faults of scenarios/drift_tags.yaml, firmware %s" % calibration.strip())
    print("largest position error of the estimate [mm] per run; bound with tags r + 2 cm = %.0f mm (r = %.0f mm)"
          % (BOUND_MM, RADIUS_MM))
    for k, (label, _, _) in enumerate(lines):
        print("  (%c) %s" % ("abc"[k], label))
    print("  seed   (a) [mm]   (b) [mm]  reads  below   (c) [mm]  reads  below")
    first = None
    failing = {label: [] for label, _, tagged in lines if tagged}
    worst = {label: 0.0 for label in failing}
    for seed in seeds:
        row, series = "  %4d" % seed, []
        for label, scenario, tagged in lines:
            errs, reads = run(scenario, seed, runs_dir)
            m = max(e for _, e, _ in errs)
            series.append(errs)
            row += "   %8.1f" % m
            if tagged:
                worst[label] = max(worst[label], m)
                if m >= BOUND_MM:
                    failing[label].append(seed)
                row += "  %5d  %5s" % (reads, "yes" if m < BOUND_MM else "NO")
        print(row)
        if first is None:
            first = (seed, series)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    seed, series = first
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for (label, _, _), errs in zip(lines, series):
        ax.plot([t for t, _, _ in errs], [e for _, e, _ in errs], lw=1, label=label)
    ax.axhline(RADIUS_MM, color="gray", ls=":", lw=1, label="r = %.0f mm" % RADIUS_MM)
    ax.axhline(BOUND_MM, color="red", ls="--", lw=1, label="r + 2 cm")
    ax.set_yscale("log")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("position error of the estimate [mm]")
    ax.set_title("drift: wheels +1.2 %% / -0.4 %%, 1 %% slip, pushes 5 mm + 0.5 deg a second,\n"
                 "UMBmark-calibrated firmware (seed %d)" % seed, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    png = os.path.join(out, "drift.png")
    fig.savefig(png, dpi=110)
    print("plot: %s" % os.path.relpath(png))
    for label in failing:
        print("%s: %d of %d seeds stay below %.0f mm (worst %.1f mm); failing seeds: %s"
              % (label, len(seeds) - len(failing[label]), len(seeds), BOUND_MM, worst[label],
                 ", ".join(map(str, failing[label])) or "none"))
    sys.exit(1 if any(failing.values()) else 0)


if __name__ == "__main__":
    main()

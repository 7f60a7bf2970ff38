"""Run a scenario through the launcher headless, for tools and tests.

    run_scenario(path, "--seed", "3") -> (exit code, stdout, stderr, run folder or None,
                                          summary dict or None)
    measured_run(path, "--seed", "3") -> (run folder, summary), for tools that judge
                                          a run themselves (experiments, calibration)

Always SPEED=max, --quiet, --no-plots, each run on a bus of its own (the
launcher's default: parallel runs never meet), or with in_process=True in one
process (tools/launch/run.py --in-process: the same truth hash, for experiments),
and with KINEMATIC on the arena's kinematic engine (run.py --kinematic);
runs_dir defaults to build/test-runs.
"""
import json
import os
import re
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


IN_PROCESS = False   # the default of in_process: experiments set it (tests keep the processes)
KINEMATIC = False    # every run on the arena's kinematic engine (run.py --kinematic): make exp-001/004 KIN=1


def run_scenario(path, *args, runs_dir=None, env=None, timeout=900, in_process=None):
    in_process = IN_PROCESS if in_process is None else in_process
    runs_dir = runs_dir or os.path.join(ROOT, "build", "test-runs")
    layout = (["--in-process"] if in_process else ["--speed", "max"]) + (["--kinematic"] if KINEMATIC else [])
    p = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "launch", "run.py"), path, "--quiet",
                        "--no-plots", "--runs-dir", runs_dir] + layout + list(args),
                       capture_output=True, text=True, timeout=timeout, env=dict(os.environ, **(env or {})))
    m = re.search(r"^run folder: (.*)$", p.stdout, re.M)
    run_dir = os.path.join(os.getcwd(), m.group(1)) if m else None
    summary = None
    if run_dir and os.path.exists(os.path.join(run_dir, "summary.json")):
        with open(os.path.join(run_dir, "summary.json")) as f:
            summary = json.load(f)
    return p.returncode, p.stdout, p.stderr, run_dir, summary


def measured_run(path, *args, runs_dir=None, timeout=900, in_process=None):
    """Run a scenario whose outcome the caller measures itself: the arena's own
    verdict (result "failed" because a true end is off, or a wall was touched)
    is accepted, but a run that did not reach its end (a stalled participant,
    bad input, no log) is not: it exits with the launcher's message."""
    rc, out, err, run_dir, summary = run_scenario(path, *args, runs_dir=runs_dir, timeout=timeout,
                                                  in_process=in_process)
    reached = summary is not None and not summary.get("stalled") and \
        summary.get("end_reason", "").startswith(("all tasks done", "duration reached"))
    if rc not in (0, 1) or not run_dir or not reached or \
            not os.path.exists(os.path.join(run_dir, "bus.lcmlog")):
        sys.exit("%s %s did not run to its end (exit %d):\n%s%s" % (os.path.relpath(path), " ".join(args), rc,
                                                                      out[-500:], err[-1500:]))
    return run_dir, summary


if __name__ == "__main__":
    if sys.argv[1:] in (["--help"], ["-h"]):
        print("usage: from runlib import run_scenario (a module; tools/launch/run.py is the launcher)\n")
        print(__doc__)
        sys.exit(0)
    print("runlib: a module to import (tools/launch/runlib.py --help); tools/launch/run.py runs a scenario", file=sys.stderr)
    sys.exit(2)


def finish(out, missed, paper, figures=()):
    """End an experiment: print the run folder and every bar missed; returns the exit
    status (1 if a bar was missed). Its figures stay in the run folder; only with
    DOCS_IMG=1 in the environment (make docs-img) are they copied into the tracked
    docs/img [(name in out, name in docs/img)]."""
    if os.environ.get("DOCS_IMG") == "1":
        img = os.path.join(ROOT, "docs", "img")
        os.makedirs(img, exist_ok=True)
        for src_name, dst_name in figures:
            shutil.copyfile(os.path.join(out, src_name), os.path.join(img, dst_name))
            print("docs/img/%s <- %s" % (dst_name, src_name))
    print("\nrun folder: %s" % out)
    if missed:
        print("bars missed:")
        for m in missed:
            print("  MISSED " + m)
        return 1
    print("every bar for paper %s held" % paper)
    return 0

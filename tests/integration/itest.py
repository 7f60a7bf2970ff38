"""Shared helpers of the integration tests (tests/integration/run_all.py and
its modules it_*.py): the paths, one check() that records failures, and a
headless run of a scenario at max speed."""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HERE = os.path.join(ROOT, "tests", "integration")
RUNS = os.path.join(ROOT, "build", "test-runs")
RUN = [sys.executable, os.path.join(ROOT, "tools", "launch", "run.py")]
sys.path[:0] = [os.path.join(ROOT, "tools", d) for d in ("launch", "log", "bench", "exp")]
from runlib import run_scenario  # noqa: E402

failures = []


def check(ok, what):
    print("  %s %s" % ("ok  " if ok else "FAIL", what))
    if not ok:
        failures.append(what)


def run(scenario, *args, env=None, timeout=600):
    """Run a scenario headless at max speed; return (rc, stdout, stderr, run_dir, summary)."""
    return run_scenario(scenario, *args, runs_dir=RUNS, env=env, timeout=timeout)


def duration_goal(path):
    """A copy of scenario path whose goal is its duration (a recording cut short: its tasks stay
    unfinished, which the verdict of goal tasks calls failed)."""
    copy = os.path.join(RUNS, "duration_" + os.path.basename(path))
    with open(path) as f, open(copy, "w") as g:
        g.write(f.read() + "\ngoal: duration\n")
    return copy


def scn(name):
    return os.path.join(HERE, "scenarios", name + ".yaml")


if __name__ == "__main__":
    print("usage: from itest import ROOT, HERE, RUNS, check, run, scn (a module of tests/integration/run_all.py)")

"""What a new user sees of a run (issue 24, also fix): make sim's progress blocks and verdict line, the run
folder's path.png and error.png, counted from what tools/log/plot_run.py drew, and where a benchmark's figure goes
(its run folder; the tracked docs/img only with DOCS_IMG=1)."""
from itest import ROOT, HERE, RUNS, RUN, check, scn  # noqa: F401

import os
import re
import subprocess

VENV_PY = os.path.join(ROOT, "build", "venv", "bin", "python")
DEFAULT = os.path.join(ROOT, "scenarios", "default.yaml")


def sim(*args):
    """run.py as make sim runs it (progress printed, no --quiet); (rc, stdout, run folder)."""
    p = subprocess.run(RUN + [DEFAULT, "--speed", "max", "--no-plots", "--runs-dir", RUNS] + list(args),
                       capture_output=True, text=True, timeout=600)
    m = re.search(r"^run folder: (.*)$", p.stdout, re.M)
    return p.returncode, p.stdout, (os.path.join(os.getcwd(), m.group(1)) if m else None)


def test_sim_output():
    """make sim on the default scenario: each progress block once (the last, t= 43.00 s with 8/8 done for R01-R03,
    not printed twice), the verdict 'ok (all tasks done)'; DURATION=10 names the tasks done:
    'ok (duration reached, 3/24 tasks)'."""
    rc, out, run_dir = sim()
    stamps = re.findall(r"^t=\s*([\d.]+) s$", out, re.M)
    times = [float(t) for t in stamps]
    check(rc == 0 and len(times) >= 2 and all(a < b for a, b in zip(times, times[1:])),
          "make sim: %d progress blocks, each at a later time than the one before (exit %d): %s"
          % (len(times), rc, ", ".join(stamps[-3:])))
    last = out[out.rfind("\nt=") + 1:].splitlines()
    check(stamps[-1:] == ["43.00"] and sum(1 for ln in last[1:4] if re.search(r"task   8/8 .* done$", ln)) == 3,
          "the last block is t= 43.00 s with R01-R03 at 8/8 done, printed once: %s" % last[:4])
    check(re.search(r"^run default: ok \(all tasks done\): ", out, re.M) is not None,
          "verdict 'run default: ok (all tasks done)': %s" % [ln for ln in out.splitlines() if ln.startswith("run ")])
    rc, out, run_dir = sim("--duration", "10")
    verdict = [ln for ln in out.splitlines() if ln.startswith("run default: ")]
    check(rc == 0 and verdict and verdict[0].startswith("run default: ok (duration reached, 3/24 tasks): 10.00 s"),
          "DURATION=10: 'run default: ok (duration reached, 3/24 tasks): 10.00 s ...' (exit %d): %s" % (rc, verdict))
    stamps = re.findall(r"^t=\s*([\d.]+) s$", out, re.M)
    check(len(stamps) == len(set(stamps)) and stamps[-1:] == ["9.90"],
          "DURATION=10: each block once, the last at t= 9.90 s (the last tick's status): %s" % stamps[-3:])


def plot(run_dir):
    p = subprocess.run([VENV_PY, os.path.join(ROOT, "tools", "log", "plot_run.py"), run_dir], capture_output=True,
                       text=True, timeout=300)
    lines = dict(ln.split(": ", 1) for ln in p.stdout.splitlines() if ln.startswith(("path.png: ", "error.png: ")))
    return p.returncode, lines, p.stderr


def test_run_plots():
    """plot_run.py on the default run (3 robots, no tags) and on rfid_line (1 robot over 3 tags): path.png holds a
    wide truth, a thinner dashed estimate above it, a start circle, an end square and 4 direction arrows per robot;
    error.png's title names RFID reads only where the scenario has tags (rfid_line: 2 reads marked)."""
    rc, out, run_dir = sim()
    rc, got, err = plot(run_dir)
    check(rc == 0 and got.get("path.png") == "3 truths, 3 estimates (dashed, thinner and above the truths), "
          "3 starts (o), 3 ends (s), 12 direction arrows", "default path.png: %s %s" % (got.get("path.png"), err[-200:]))
    check(got.get("error.png") == "title 'odometric position error', 0 RFID reads marked",
          "default error.png (no tags): %s" % got.get("error.png"))
    p = subprocess.run(RUN + [scn("rfid_line"), "--speed", "max", "--quiet", "--no-plots", "--runs-dir", RUNS],
                       capture_output=True, text=True, timeout=600)
    m = re.search(r"^run folder: (.*)$", p.stdout, re.M)
    rc, got, err = plot(m.group(1)) if m else (None, {}, p.stderr)
    check(rc == 0 and got.get("path.png") == "1 truths, 1 estimates (dashed, thinner and above the truths), "
          "1 starts (o), 1 ends (s), 4 direction arrows", "rfid_line path.png: %s %s" % (got.get("path.png"), err[-200:]))
    check(got.get("error.png") == "title 'odometric position error (faint lines: RFID reads)', 2 RFID reads marked",
          "rfid_line error.png (3 tags, 2 within reach): %s" % got.get("error.png"))


def test_tracked_figures():
    """make bench-viewer writes its paper 000 screenshot into runs/<time>-bench-viewer/, the tracked
    docs/img/viewer_paper000.png only with DOCS_IMG=1; make -n bench-viewer names no docs/img path."""
    code = ("import sys; sys.path.insert(0, 'tools/bench'); import bench_viewer as b\n"
            "print(b.screenshot_path(None, {})); print(b.screenshot_path(None, {'DOCS_IMG': '1'}));"
            "print(b.screenshot_path('x/y.png', {'DOCS_IMG': '1'}))")
    p = subprocess.run([VENV_PY, "-c", code], capture_output=True, text=True, timeout=60, cwd=ROOT)
    got = [os.path.relpath(x, ROOT) for x in p.stdout.split()]
    check(p.returncode == 0 and len(got) == 3 and re.match(r"runs/\d{8}-\d{6}-bench-viewer/viewer_paper000\.png$",
                                                         got[0]) is not None,
          "the screenshot by default: %s (want runs/<time>-bench-viewer/viewer_paper000.png) %s"
          % (got[:1], p.stderr.strip()[-200:]))
    check(got[1:] == ["docs/img/viewer_paper000.png", "x/y.png"],
          "DOCS_IMG=1: the tracked docs/img/viewer_paper000.png; an explicit --screenshot kept: %s" % got[1:])
    p = subprocess.run(["make", "--no-print-directory", "-n", "-C", ROOT, "bench-viewer"], capture_output=True,
                       text=True, timeout=60)
    line = [ln for ln in p.stdout.splitlines() if "bench_viewer.py" in ln]
    check(p.returncode == 0 and len(line) == 1 and "docs/img" not in line[0],
          "make -n bench-viewer: %s" % (line or p.stderr.strip()[-200:]))


TESTS = [test_sim_output, test_run_plots, test_tracked_figures]

if __name__ == "__main__":
    print("usage: it_runout is a module of tests/integration/run_all.py: run_all.py test_sim_output test_run_plots test_tracked_figures")

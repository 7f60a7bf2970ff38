#!/usr/bin/env python3
"""bench-viewer: what the browser viewer costs a run, and whether it keeps up.

    tools/bench/bench_viewer.py [--robots 50] [--rounds 3] [--screenshot PNG | --no-screenshot]

1. cost: the same N-robot run (robots on a grid, each driving 200 mm
   squares) at SPEED=max, alternately without and with the viewer serving a
   headless Chromium page that draws every state it gets; prints each run's
   real-time factor and the median cost in percent.
2. keep-up: the same run at speed 1 with the page open; every 0.5 s of wall
   time it reads the tick the page shows and the newest tick on the bus (an
   independent LCM listener), and prints the page's lag (median, worst) and
   its frame rate.
3. the screenshot: paper 000's S000-1 (scenarios/paper000_track.yaml)
   recorded at SPEED=max, replayed in the page at 30 s and saved as PNG
   into runs/<time>-bench-viewer/viewer_paper000.png (--screenshot PNG
   elsewhere; DOCS_IMG=1: the tracked docs/img/viewer_paper000.png of the
   README, the only way this benchmark changes a tracked file).
The page (Chromium) and its server run on the last core, beside lcm-logger,
where `make sim VIEW=1` puts the server; the lockstep keeps the others.
Figures, not assertions: they depend on the machine's load (printed).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "build", "lcmtypes", "python"))
sys.path.insert(0, os.path.join(ROOT, "tools", "viewer"))
from browser import browser, start_viewer  # noqa: E402


def grid_scenario(path, n):
    """n robots on a 350 mm grid, each driving 200 mm squares for the whole run."""
    cols = 8
    lines = ["# bench-viewer: %d robots, each driving 200 mm squares" % n, "name: robots%d" % n, "seed: 1",
             "duration_s: 600", "goal: duration", "arena: {x_mm: [0, 3200], y_mm: [0, 3200], walls: true}",
             "robots:"]
    for i in range(n):
        x, y = 300 + 350 * (i % cols), 300 + 350 * (i // cols)
        lines.append("  - {id: %d, start: {x_mm: %d, y_mm: %d, theta_deg: 0}, tasks_repeat: 100, "
                     "tasks: [{straight_mm: 200}, {rotate_deg: 90}]}" % (i + 1, x, y))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


ALL_CPUS = sorted(os.sched_getaffinity(0))   # before main() keeps this process to the last one


def on_all_cpus():   # a run lays its processes out over every core (tools/launch/run.py)
    os.sched_setaffinity(0, ALL_CPUS)


def launch(scenario, runs, speed, duration):
    p = subprocess.Popen([sys.executable, os.path.join(ROOT, "tools", "launch", "run.py"), scenario, "--speed", speed,
                          "--duration", str(duration), "--quiet", "--no-plots", "--runs-dir", runs],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, preexec_fn=on_all_cpus)
    t0 = time.time()
    while time.time() - t0 < 30:
        for d in os.listdir(runs):
            if os.path.exists(os.path.join(runs, d, "run.id")) and os.path.exists(os.path.join(runs, d, "bus.url")):
                return p, os.path.join(runs, d)
        time.sleep(0.05)
    p.kill()
    raise SystemExit("bench-viewer: the run did not start: %s" % p.stdout.read())


def summary(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        return json.load(f)


def one_run(scenario, duration, drv):
    """A SPEED=max run, with the page on it if drv; its real-time factor."""
    runs = tempfile.mkdtemp(prefix="ftb-bench-viewer-")
    p, run_dir = launch(scenario, runs, "max", duration)
    viewer = None
    if drv:
        viewer, url = start_viewer(["--run", run_dir])
        drv.get(url)
    out, _ = p.communicate(timeout=900)
    if viewer:
        viewer.kill()
    s = summary(run_dir)
    subprocess.run(["rm", "-rf", runs])
    if p.returncode != 0:
        raise SystemExit("bench-viewer: run failed (exit %d): %s" % (p.returncode, out[-500:]))
    return s["realtime_factor"]


def cost(scenario, n, rounds, duration, drv):
    plain, viewed = [], []
    for k in range(rounds):   # alternate, so a change of the machine's load hits both
        plain.append(one_run(scenario, duration, None))
        viewed.append(one_run(scenario, duration, drv))
        print("  round %d: without the page %.1fx, with it %.1fx" % (k + 1, plain[-1], viewed[-1]), flush=True)
    a, b = statistics.median(plain), statistics.median(viewed)
    print("cost: %d robots at SPEED=max, %d s simulated: %.1fx without the page, %.1fx with it (medians of %d): "
          "%.1f %% of the real-time factor" % (n, duration, a, b, rounds, 100.0 * (a - b) / a), flush=True)


def keep_up(scenario, n, seconds, drv):
    import lcm
    import ftb
    runs = tempfile.mkdtemp(prefix="ftb-bench-viewer-")
    p, run_dir = launch(scenario, runs, "1", seconds + 10)
    with open(os.path.join(run_dir, "bus.url")) as f:
        lc = lcm.LCM(f.read().strip())
    newest = {"tick": -1}
    lc.subscribe("SIM_TICK", lambda ch, data: newest.update(tick=ftb.sim_tick_t.decode(data).tick))
    stop = []
    threading.Thread(target=lambda: [lc.handle_timeout(50) for _ in iter(lambda: not stop, False)],
                     daemon=True).start()
    viewer, url = start_viewer(["--run", run_dir])
    drv.get(url)
    time.sleep(2.0)
    lags, f0, t0 = [], None, None
    for _ in range(int(seconds / 0.5)):
        time.sleep(0.5)
        shown = int(drv.execute_script("return document.body.dataset.tick || -1"))
        frames = int(drv.execute_script("return document.body.dataset.frames || 0"))
        if f0 is None:
            f0, t0 = frames, time.time()
        lags.append((newest["tick"] - shown) * 10.0)   # ticks of 10 ms of simulated time, at speed 1 = ms
    fps = (frames - f0) / (time.time() - t0)
    stop.append(1)
    viewer.kill()
    p.terminate()
    p.wait(timeout=30)
    subprocess.run(["rm", "-rf", runs])
    print("keep-up: %d robots at speed 1 for %d s: the page shows a tick %.0f ms behind the bus (median), "
          "%.0f ms at worst, %.1f frames/s" % (n, seconds, statistics.median(lags), max(lags), fps), flush=True)


def screenshot(png, drv):
    runs = tempfile.mkdtemp(prefix="ftb-bench-viewer-")
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "launch", "run.py"),
                        os.path.join(ROOT, "scenarios", "paper000_track.yaml"), "--speed", "max", "--duration", "40",
                        "--quiet", "--no-plots", "--runs-dir", runs], capture_output=True, text=True,
                       preexec_fn=on_all_cpus)
    run_dir = os.path.join(runs, os.listdir(runs)[0]) if os.listdir(runs) else None
    if not run_dir or not os.path.exists(os.path.join(run_dir, "bus.lcmlog")):   # a failed verdict still records
        raise SystemExit("bench-viewer: the paper 000 run left no log: %s" % r.stderr[-500:])
    viewer, url = start_viewer(["--log", os.path.join(run_dir, "bus.lcmlog")])
    import urllib.request
    drv.get(url)
    time.sleep(1.0)
    def control(body):
        req = urllib.request.Request(url + "control", data=json.dumps(body).encode(), method="POST")
        return json.load(urllib.request.urlopen(req))
    control({"action": "seek", "t_s": 0.0})      # played from the start, so the paths are drawn
    control({"action": "speed", "speed": 10.0})
    while True:
        with urllib.request.urlopen(url + "state") as r:
            s = json.load(r)
        if s["timeline"]["now_us"] - s["timeline"]["start_us"] >= 29.5e6:
            break
        time.sleep(0.05)
    control({"action": "pause"})
    control({"action": "seek", "t_s": 30.0})
    time.sleep(1.0)
    drv.save_screenshot(png)
    viewer.kill()
    subprocess.run(["rm", "-rf", runs])
    print("screenshot: %s (paper 000, S000-1, replayed at 30 s)" % os.path.relpath(png, ROOT))


def screenshot_path(arg, env=os.environ):
    """Where the screenshot goes: the --screenshot PNG given, else the tracked docs/img/viewer_paper000.png with
    DOCS_IMG=1 in env, else runs/<time>-bench-viewer/viewer_paper000.png (a benchmark writes into its run folder)."""
    if arg:
        return os.path.abspath(arg)
    if env.get("DOCS_IMG") == "1":
        return os.path.join(ROOT, "docs", "img", "viewer_paper000.png")
    import datetime
    return os.path.join(ROOT, "runs", datetime.datetime.now().strftime("%Y%m%d-%H%M%S") + "-bench-viewer",
                        "viewer_paper000.png")


def main():
    ap = argparse.ArgumentParser(prog="bench_viewer.py", description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("--robots", type=int, default=50, help="robots in the run (default 50)")
    ap.add_argument("--rounds", type=int, default=3, help="runs with and without the page (default 3)")
    ap.add_argument("--duration", type=int, default=30, help="simulated seconds of each SPEED=max run (default 30)")
    ap.add_argument("--keep-up-s", type=int, default=10, help="wall seconds of the speed-1 check (default 10)")
    ap.add_argument("--screenshot", metavar="PNG", help="the paper 000 screenshot's path (default "
                    "runs/<time>-bench-viewer/viewer_paper000.png; docs/img/viewer_paper000.png with DOCS_IMG=1)")
    ap.add_argument("--no-screenshot", action="store_true", help="no paper 000 screenshot")
    a = ap.parse_args()
    if not 1 <= a.robots <= 64:
        ap.error("--robots must be in [1, 64]")
    # the page and its server on the last core, beside lcm-logger, where `make sim VIEW=1` puts the
    # server (tools/launch/run.py keeps the lockstep on the others); chromium and viewer.py inherit it
    cpus = ALL_CPUS
    if len(cpus) > 1:
        os.sched_setaffinity(0, {cpus[-1]})
    print("bench-viewer on %d cores (page and server on core %d), load average %s"
          % (len(cpus), cpus[-1], " ".join(open("/proc/loadavg").read().split()[:3])))
    scenario = os.path.join(tempfile.mkdtemp(prefix="ftb-bench-viewer-scn-"), "robots%d.yaml" % a.robots)
    grid_scenario(scenario, a.robots)
    drv = browser()
    try:
        cost(scenario, a.robots, a.rounds, a.duration, drv)
        keep_up(scenario, a.robots, a.keep_up_s, drv)
        if not a.no_screenshot:
            png = screenshot_path(a.screenshot)
            os.makedirs(os.path.dirname(png), exist_ok=True)
            screenshot(png, drv)
    finally:
        drv.quit()
    return 0


if __name__ == "__main__":
    sys.exit(main())

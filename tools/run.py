#!/usr/bin/env python3
"""Launcher: run one scenario with every process it needs, and record it.

    tools/run.py SCENARIO [--speed max|FACTOR] [--duration S] [--seed N]
                 [--runs-dir DIR] [--quiet] [--lcm-url URL | --private-bus]

It validates the scenario first (exit 2 with file:line: field: message,
before any process starts), makes runs/<time>-<name>/ holding the scenario
as run (scenario.yaml, overrides applied), the whole bus recorded by
lcm-logger (bus.lcmlog) and the arena's summary.json, then starts the
logger, one robot process per robot, the command center and the arena on one
LCM bus (UDP multicast, ttl=0: this host only): LCM's default one, so that
`make spy` sees the run, or with --private-bus a group of its own, so that
parallel runs (tests) never hear each other.

It forwards Ctrl-C, leaves no process behind whatever fails, and exits
non-zero when the run failed: 1 run failed (a process died or stalled),
2 bad input, 130 interrupted. The last line printed names the run folder.
"""
import argparse
import datetime
import json
import os
import re
import signal
import subprocess
import sys
import time

import lcmlog

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "build", "bin")
LOGGER_SHIM = os.path.join(ROOT, "build", "lib", "liblogger_unbounded.so")
# CPU placement. Lockstep is a ping-pong of small UDP messages between the
# processes of a run; on this 2-core VM it goes faster on one core than
# spread over two (cross-core wakeups cost more than they gain), and
# lcm-logger, which takes every message of the bus, then has a core of its
# own and never holds the lockstep up. So the lockstep processes share all
# CPUs but the last, and the logger gets the last. FTB_PIN=none
# turns this off. (Measured on this machine: 3 robots at SPEED=max, 34x
# spread over both cores, 75-95x split.)
# The camera (sim/camera) is the exception: it acks its tick at once and
# renders and tracks the frame afterwards, while the lockstep goes on, so
# it runs on the logger's CPU, where that work overlaps the lockstep's
# instead of adding to it. lcm-logger still takes every message: its queue
# limit is lifted (tools/logger_unbounded.c) and the kernel buffers what
# arrives while the camera has the CPU (summary.json log_ticks_recorded
# shows it: ticks + 3).
_cpus = sorted(os.sched_getaffinity(0))
if os.environ.get("FTB_PIN", "split") == "split" and len(_cpus) >= 2:
    SIM_CPUS, LOGGER_CPUS = set(_cpus[:-1]), {_cpus[-1]}
else:
    SIM_CPUS = LOGGER_CPUS = None


def fail(msg, code):
    print("run: " + msg, file=sys.stderr)
    sys.exit(code)


def scenario_info(path):
    """Validate with the same C loader the processes use; return its info."""
    p = subprocess.run([os.path.join(BIN, "scenario-check"), "--info", path],
                       capture_output=True, text=True)
    if p.returncode != 0:
        sys.stderr.write(p.stderr)
        sys.exit(2)
    info = dict(line.split("=", 1) for line in p.stdout.splitlines() if "=" in line)
    info["robots"] = [int(x) for x in info["robots"].split()]
    return info


def scenario_as_run(text, seed, duration):
    """The scenario text with the command-line overrides written in."""
    for key, val in (("seed", seed), ("duration_s", duration)):
        if val is None:
            continue
        text, n = re.subn(r"(?m)^%s:[^\n#]*" % key, "%s: %s " % (key, val), text, count=1)
        if n != 1:
            text += "\n%s: %s\n" % (key, val)
    return text


def make_run_dir(runs_dir, name):
    stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
    base = os.path.join(runs_dir, "%s-%s" % (stamp, name))
    path, n = base, 1
    while os.path.exists(path):
        n += 1
        path = "%s-%d" % (base, n)
    os.makedirs(path)
    return path


def private_lcm_url():
    """A multicast group and port of our own, from the pid (ttl=0: host only)."""
    pid = os.getpid()
    return "udpm://239.255.%d.%d:%d?ttl=0" % (76 + (pid >> 16) % 100, (pid >> 8) % 250 + 1,
                                              20000 + pid % 20000)


class Procs:
    """The run's processes; kill_all() leaves none behind."""

    def __init__(self):
        self.procs = []          # (name, Popen)

    def start(self, name, argv, cpus=None, **kw):
        p = subprocess.Popen(argv, start_new_session=True,
                             preexec_fn=(lambda: os.sched_setaffinity(0, cpus)) if cpus else None, **kw)
        self.procs.append((name, p))
        return p

    def signal_all(self, sig, names=None):
        for name, p in self.procs:
            if p.poll() is None and (names is None or name in names):
                try:
                    os.killpg(p.pid, sig)
                except ProcessLookupError:
                    pass

    def wait_all(self, timeout, names=None):
        end = time.monotonic() + timeout
        for name, p in self.procs:
            if names is not None and name not in names:
                continue
            try:
                p.wait(max(0.0, end - time.monotonic()))
            except subprocess.TimeoutExpired:
                pass
        return all(p.poll() is not None for n, p in self.procs if names is None or n in names)

    def kill_all(self):
        workers = [n for n, _ in self.procs if n != "lcm-logger"]
        self.signal_all(signal.SIGTERM, workers)
        if not self.wait_all(2.0, workers):
            self.signal_all(signal.SIGKILL, workers)
            self.wait_all(2.0, workers)
        # The logger last, with SIGINT so that it flushes and closes the log.
        self.signal_all(signal.SIGINT, ["lcm-logger"])
        if not self.wait_all(5.0, ["lcm-logger"]):
            self.signal_all(signal.SIGKILL)
            self.wait_all(2.0)


def print_summary(summary, out):
    s = summary
    print("run %s: %s (%s): %.2f s simulated in %.2f s wall, %.0fx real time, seed %s, "
          "truth hash %s" % (s["scenario"], s["result"], s["end_reason"], s["sim_time_s"],
                             s["wall_time_s"], s["realtime_factor"], s["seed"], s["truth_hash"]),
          file=out)
    print("  robot  tasks    end error (mm, deg)   odometry error (mm, deg)", file=out)
    for r in s["robots"]:
        odo = ("%8.1f %7.2f" % (r["odom_error_mm"], r["odom_error_deg"])
               if r["odom_error_mm"] is not None else "     n/a     n/a")
        print("  R%02d   %3d/%-3d  %8.1f %7.2f           %s%s" % (
            r["id"], r["tasks_done"], r["tasks_total"], r["end_error_mm"], r["end_error_deg"], odo,
            "   (tasks unfinished: end error is to the end of the whole list)"
            if r["tasks_done"] < r["tasks_total"] else ""), file=out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario")
    ap.add_argument("--speed", default="1", help="max, or a factor of real time (default 1)")
    ap.add_argument("--duration", type=float, help="override duration_s [s]")
    ap.add_argument("--seed", type=int, help="override the master seed")
    ap.add_argument("--runs-dir", default=os.path.join(ROOT, "runs"))
    ap.add_argument("--quiet", action="store_true", help="no live progress")
    ap.add_argument("--no-plots", action="store_true", help="skip path.png and error.png")
    ap.add_argument("--lcm-url", help="LCM URL to run on (default: LCM_DEFAULT_URL, else LCM's "
                                      "default udpm://239.255.76.67:7667?ttl=0, which make spy watches)")
    ap.add_argument("--robots-per-process", type=int, default=0, metavar="N",
                    help="robots hosted by each robot process (default 0: all in one, the fastest; "
                         "1: a process per robot, as on hardware)")
    ap.add_argument("--private-bus", action="store_true",
                    help="run on a multicast group of its own, so parallel runs never meet (tests)")
    a = ap.parse_args()
    if a.speed != "max":
        try:
            if not 0 < float(a.speed) <= 1000:
                raise ValueError
        except ValueError:
            fail("--speed: '%s' is neither max nor a factor in (0, 1000]" % a.speed, 2)
    for path in [os.path.join(BIN, t) for t in ("scenario-check", "arena", "robot", "cc")] + [LOGGER_SHIM]:
        if not os.path.exists(path):
            fail("%s is missing: run make build" % path, 2)

    info = scenario_info(a.scenario)
    run_dir = make_run_dir(a.runs_dir, info["name"])
    scn = os.path.join(run_dir, "scenario.yaml")
    with open(a.scenario) as f:
        text = f.read()
    with open(scn, "w") as f:
        f.write(scenario_as_run(text, a.seed, a.duration))
    scenario_info(scn)   # the as-run copy must be as valid as the original

    url = a.lcm_url or (private_lcm_url() if a.private_bus else
                        os.environ.get("LCM_DEFAULT_URL", "udpm://239.255.76.67:7667?ttl=0"))
    if "recv_buf_size" not in url:
        # A bigger kernel receive buffer (capped by net.core.rmem_max) lets a
        # process that is not scheduled for a while lose no packets: a lost
        # task or status is repaired by the protocol, but later, which would
        # change the run. It is a local option: spy and logplayer still meet us.
        url += ("&" if "?" in url else "?") + "recv_buf_size=4194304"
    env = dict(os.environ, LCM_DEFAULT_URL=url)
    common = ["--scenario", scn, "--lcm", url]
    quiet = ["--quiet"] if a.quiet else []
    procs = Procs()
    interrupted = []

    def on_sigint(sig, frame):
        interrupted.append(sig)
    signal.signal(signal.SIGINT, on_sigint)
    signal.signal(signal.SIGTERM, on_sigint)

    log = os.path.join(run_dir, "bus.lcmlog")
    code = 1
    failure = None
    try:
        # LCM 1.3.1's lcm-logger drops messages whenever its 30-message queue
        # fills; the preloaded shim lifts that limit (tools/logger_unbounded.c).
        logger_env = dict(env, LD_PRELOAD=LOGGER_SHIM)
        logger_out = open(os.path.join(run_dir, "lcm-logger.txt"), "w")   # its chatter, off the terminal
        procs.start("lcm-logger", ["lcm-logger", "-q", "-f", "--lcm-url=" + url, log],
                    cpus=LOGGER_CPUS, env=logger_env, stdout=logger_out, stderr=subprocess.STDOUT)
        t0 = time.monotonic()
        while not os.path.exists(log) and time.monotonic() - t0 < 5:
            time.sleep(0.02)
        if not os.path.exists(log):
            fail("lcm-logger did not start (no %s after 5 s)" % log, 1)
        ids = info["robots"]
        per = a.robots_per_process or len(ids)
        for group in (ids[i:i + per] for i in range(0, len(ids), per)):
            name = "R%02d" % group[0] if len(group) == 1 else "R%02d-R%02d" % (group[0], group[-1])
            procs.start(name, [os.path.join(BIN, "robot"), "--id", ",".join(map(str, group))]
                        + common, cpus=SIM_CPUS, env=env)
        procs.start("cc", [os.path.join(BIN, "cc")] + common + quiet, cpus=SIM_CPUS, env=env)
        if info.get("camera") == "1":   # overhead camera emulator + tracker (sim/camera)
            procs.start("camera", [os.path.join(BIN, "camera")] + common + quiet, cpus=LOGGER_CPUS, env=env)
        arena = procs.start("arena", [os.path.join(BIN, "arena"), "--speed", a.speed,
                                      "--summary", os.path.join(run_dir, "summary.json")]
                            + common + quiet, cpus=SIM_CPUS, env=env)
        failure = None
        while failure is None:
            if interrupted:
                procs.signal_all(signal.SIGINT, ["arena"])
                arena.wait(10)
                failure = "interrupted"
                break
            for name, p in procs.procs:
                rc = p.poll()
                if rc is None or name == "arena" and rc == 0:
                    continue
                what = ("was killed by signal %d" % -rc) if rc < 0 else ("exited with status %d" % rc)
                if name == "arena" or rc != 0:
                    failure = "%s (pid %d) %s" % (name, p.pid, what)
                    break
            if arena.poll() == 0:
                break
            time.sleep(0.05)
        if failure is None:
            # The arena ended the run: the others see SIM_TICK -1 and exit.
            workers = [n for n, _ in procs.procs if n not in ("lcm-logger", "arena")]
            procs.wait_all(5.0, workers)
            bad = [(n, p.returncode) for n, p in procs.procs if n in workers and p.returncode]
            if bad:
                failure = ", ".join("%s exited with status %s" % b for b in bad)
        if failure is None:
            code = 0
        elif failure == "interrupted":
            code = 130
            print("run: interrupted", file=sys.stderr)
        else:
            code = 1
            print("run: run failed: %s" % failure, file=sys.stderr)
    finally:
        procs.kill_all()

    summary_path = os.path.join(run_dir, "summary.json")
    if os.path.exists(summary_path):
        with open(summary_path) as f:
            summary = json.load(f)
        if failure not in (None, "interrupted"):
            # The arena was stopped by us: say why in the record of the run.
            summary["result"], summary["end_reason"] = "failed", failure
        # Did lcm-logger keep up? Every tick, plus the end-of-run ticks.
        try:
            recorded = lcmlog.channel_counts(log).get("SIM_TICK", 0)
        except (OSError, lcmlog.LogError) as e:
            print("run: warning: %s" % e, file=sys.stderr)
            recorded = 0
        summary["log_ticks_recorded"] = recorded
        if recorded < summary["ticks"]:
            print("run: warning: bus.lcmlog holds %d of the %d ticks: lcm-logger fell behind"
                  % (recorded, summary["ticks"]), file=sys.stderr)
        with open(summary_path, "w") as f:
            json.dump(summary, f, indent=2)
        print_summary(summary, sys.stdout)
        if code == 0 and summary["result"] != "ok":
            code = 1
    else:
        print("run: no summary.json (the arena did not finish)", file=sys.stderr)
        code = code or 1
    venv_py = os.path.join(ROOT, "build", "venv", "bin", "python")
    if not a.no_plots and os.path.exists(os.path.join(run_dir, "bus.lcmlog")):
        if os.access(venv_py, os.X_OK):
            subprocess.run([venv_py, os.path.join(ROOT, "tools", "plot_run.py"), run_dir],
                           stdout=subprocess.DEVNULL)
        else:
            print("run: no plots (build/venv is missing: make build/venv/.ok)", file=sys.stderr)
    print("run folder: %s" % os.path.relpath(run_dir, os.getcwd()))
    sys.exit(code)


if __name__ == "__main__":
    main()

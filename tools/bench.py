#!/usr/bin/env python3
"""Speed benchmark: how much faster than real time a lockstep run goes, and
where the time per tick goes. Prints figures; asserts nothing (speed is a
measurement, not a test).

    tools/bench.py [--scenario FILE] [--repeat N] [--duration S]

For each repeat it runs the scenario through the real launcher at
SPEED=max (real LCM udpm, lcm-logger recording) and reads summary.json:
realtime factor, wall time per tick split into publish+wait-for-acks
(the lockstep protocol: every participant's work and its messages) and
physics, plus the CPU time all processes used per tick (user and kernel,
from the launcher's rusage). Then it times the physics alone
(build/bin/bench-physics) for 1, 3 and 10 robots.
"""
import argparse
import json
import os
import re
import resource
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def one_run(scenario, duration):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    args = [sys.executable, os.path.join(ROOT, "tools", "run.py"), scenario, "--speed", "max",
            "--quiet", "--private-bus", "--runs-dir", os.path.join(ROOT, "build", "bench-runs")]
    if duration:
        args += ["--duration", str(duration)]
    p = subprocess.run(args, capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    m = re.search(r"^run folder: (.*)$", p.stdout, re.M)
    if p.returncode or not m:
        sys.exit("bench: run failed (exit %d):\n%s" % (p.returncode, p.stderr))
    with open(os.path.join(m.group(1), "summary.json")) as f:
        s = json.load(f)
    ticks = s["ticks"]
    s["cpu_user_us_per_tick"] = 1e6 * (after.ru_utime - before.ru_utime) / ticks
    s["cpu_sys_us_per_tick"] = 1e6 * (after.ru_stime - before.ru_stime) / ticks
    s["ctx_switches_per_tick"] = ((after.ru_nvcsw - before.ru_nvcsw) +
                                  (after.ru_nivcsw - before.ru_nivcsw)) / ticks
    return s


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "default.yaml"))
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--duration", type=float)
    a = ap.parse_args()

    print("bench: %s, %d runs at SPEED=max on %d cores" % (os.path.relpath(a.scenario), a.repeat,
                                                            os.cpu_count()))
    print("  run  sim s  wall s  x real time  us/tick: protocol  physics  total   "
          "cpu us/tick: user  kernel  ctx sw/tick")
    runs = []
    for i in range(a.repeat):
        s = one_run(a.scenario, a.duration)
        t = s["time_per_tick_us"]
        runs.append(s)
        print("  %3d  %5.1f  %6.2f  %11.1f  %17.1f  %7.1f  %5.1f   %16.1f  %6.1f  %11.1f" % (
            i + 1, s["sim_time_s"], s["wall_time_s"], s["realtime_factor"],
            t["publish_and_wait_for_acks"], t["physics"], t["total"],
            s["cpu_user_us_per_tick"], s["cpu_sys_us_per_tick"], s["ctx_switches_per_tick"]))
    rtf = [s["realtime_factor"] for s in runs]
    print("realtime factor: median %.1fx, min %.1fx, max %.1fx (tick %d ms, %d robots)" % (
        statistics.median(rtf), min(rtf), max(rtf), runs[0]["tick_ms"], len(runs[0]["robots"])))
    med = sorted(runs, key=lambda s: s["realtime_factor"])[len(runs) // 2]
    t = med["time_per_tick_us"]
    print("where a tick goes (median run): protocol %.0f%% (%.0f us), physics %.0f%% (%.0f us); "
          "all processes together used %.0f us of CPU per tick, %.0f%% of it in the kernel" % (
              100 * t["publish_and_wait_for_acks"] / t["total"], t["publish_and_wait_for_acks"],
              100 * t["physics"] / t["total"], t["physics"],
              med["cpu_user_us_per_tick"] + med["cpu_sys_us_per_tick"],
              100 * med["cpu_sys_us_per_tick"] / (med["cpu_user_us_per_tick"] + med["cpu_sys_us_per_tick"])))
    bp = os.path.join(ROOT, "build", "bin", "bench-physics")
    if os.access(bp, os.X_OK):
        print("physics alone (%s):" % os.path.relpath(bp))
        sys.stdout.flush()
        subprocess.run([bp, "10"])


if __name__ == "__main__":
    main()

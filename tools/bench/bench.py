#!/usr/bin/env python3
"""Speed benchmark: how much faster than real time a lockstep run goes, and
where the time per tick goes. Prints figures; asserts nothing (speed is a
measurement, not a test).

    tools/bench/bench.py [--scenario FILE] [--repeat N] [--duration S]
    tools/bench/bench.py --camera [--repeat N]

For each repeat it runs the scenario through the real launcher at
SPEED=max (real LCM udpm, lcm-logger recording) and reads summary.json:
realtime factor, wall time per tick split into publish+wait-for-acks
(the lockstep protocol: every participant's work and its messages) and
physics, plus the CPU time all processes used per tick (user and kernel,
from the launcher's rusage). Then the signatures' cost (common/bus_auth.h):
as many signed and unsigned (run.py --unsigned) runs, interleaved, with
their realtime factors and wall time per tick side by side, and the cost
per message (build/bin/bench-auth: sign and check, ns). Then it times the
physics alone (build/bin/bench-physics) for 1, 3 and 10 robots.

--camera: the 3-robot camera scenario (tests/integration/scenarios/
camera.yaml, 30 fps) against the same scenario without its camera section,
each run --repeat times: realtime factor, and the CPU each process of the
run used per tick (user + kernel from /proc/<pid>/task/*/schedstat, sampled
every 10 ms until the process is gone, so the last few ms of each process
are missed; start-up included), which shows whether the camera is the
slowest process; plus whether the log stayed complete (summary.json
log_ticks_recorded == ticks + 3). Then the steady state, start-up left out:
the camera's own CPU per tick from its first ack of tick 0 to the end
(CLOCK_PROCESS_CPUTIME_ID, written to $FTB_CAMERA_STATS, split into
rendering, detection, output and the bus), beside the arena's, robots' and
command center's schedstat CPU over the same CLOCK_MONOTONIC window.
"""
import argparse
import json
import os
import re
import resource
import statistics
import subprocess
import sys
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def proc_cpu_s(pid):
    """(name, CPU seconds run by all its threads) of a process, None once it is gone.
    /proc/<pid>/task/*/schedstat: nanoseconds on a CPU (stat's utime + stime
    count in 10 ms clock ticks, too coarse for runs of a fraction of a second)."""
    try:
        with open("/proc/%d/comm" % pid) as f:
            comm = f.read().strip()
        total = 0
        for tid in os.listdir("/proc/%d/task" % pid):
            with open("/proc/%d/task/%s/schedstat" % (pid, tid)) as f:
                total += int(f.read().split()[0])
    except (OSError, ValueError):
        return None
    return comm, total * 1e-9


def watch_children(p, cpu, stop, series):
    """Sample the CPU time of each child of the launcher (pid p) every 10 ms,
    from the last CPU (the logger's), away from the lockstep processes;
    series[pid] gets every sample as (CLOCK_MONOTONIC s, CPU s)."""
    cpus = sorted(os.sched_getaffinity(0))
    os.sched_setaffinity(0, {cpus[-1]})   # this thread only
    while not stop.is_set():
        try:
            with open("/proc/%d/task/%d/children" % (p, p)) as f:
                kids = [int(x) for x in f.read().split()]
        except OSError:
            kids = []
        for k in set(kids) | set(cpu):
            got = proc_cpu_s(k)
            if got:
                cpu[k] = got
                series.setdefault(k, []).append((time.monotonic(), got[1]))
        time.sleep(0.01)


def cpu_at(samples, t):
    """A process's CPU seconds at monotonic time t, linear between samples."""
    if not samples:
        return None
    if t <= samples[0][0]:
        return samples[0][1]
    for (t0, c0), (t1, c1) in zip(samples, samples[1:]):
        if t <= t1:
            return c0 + (c1 - c0) * (t - t0) / (t1 - t0) if t1 > t0 else c1
    return samples[-1][1]


def one_run(scenario, duration, per_process=False, extra=(), root=None):
    """One run of scenario at SPEED=max through the launcher (extra: more of its
    flags; root: the checkout whose launcher and build run it, default this
    one): its summary.json, with the CPU per tick of every process if
    per_process, run_dir and log_bytes (bus.lcmlog's size). Exits with the
    launcher's stderr if the run failed."""
    stats_path = os.path.join(ROOT, "build", "bench-runs", "camera_stats_%d.json" % os.getpid())
    env = dict(os.environ)
    if per_process:   # the camera writes its steady-state CPU here (sim/camera/main.cpp)
        env["FTB_CAMERA_STATS"] = stats_path
        if os.path.exists(stats_path):
            os.unlink(stats_path)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    args = [sys.executable, os.path.join(root or ROOT, "tools", "launch", "run.py"), scenario, "--speed", "max",
            "--quiet", "--no-plots", "--private-bus", "--runs-dir",
            os.path.join(ROOT, "build", "bench-runs")]
    if duration:
        args += ["--duration", str(duration)]
    args += list(extra)
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=env)
    cpu, series, stop = {}, {}, threading.Event()
    if per_process:
        w = threading.Thread(target=watch_children, args=(proc.pid, cpu, stop, series))
        w.start()
    out, err = proc.communicate()
    stop.set()
    if per_process:
        w.join()
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    m = re.search(r"^run folder: (.*)$", out, re.M)
    if proc.returncode or not m:
        sys.exit("bench: run failed (exit %d):\n%s" % (proc.returncode, err))
    run_dir = os.path.abspath(m.group(1))   # printed relative to our working directory
    with open(os.path.join(run_dir, "summary.json")) as f:
        s = json.load(f)
    s["run_dir"] = run_dir
    s["rtf"] = s["sim_time_s"] / s["wall_time_s"] if s["wall_time_s"] > 0 else None   # summary.json rounds to 0.1
    log = os.path.join(run_dir, "bus.lcmlog")
    s["log_bytes"] = os.path.getsize(log) if os.path.exists(log) else None
    ticks = s["ticks"]
    s["cpu_us_per_tick_by_process"] = {}
    for comm, sec in cpu.values():
        name = "robots" if comm == "robot" else comm
        d = s["cpu_us_per_tick_by_process"]
        d[name] = d.get(name, 0.0) + 1e6 * sec / ticks
    if per_process and os.path.exists(stats_path):
        # the camera's steady state (after tick 0 to the end, its own clock_gettime
        # figures) and every other process's CPU over the same window (schedstat)
        with open(stats_path) as f:
            cam = json.load(f)
        os.unlink(stats_path)
        s["camera_steady"] = cam
        s["cpu_us_per_tick_in_window"] = {}
        for pid, (comm, _) in cpu.items():
            c0, c1 = (cpu_at(series.get(pid), cam[k]) for k in ("wall0_s", "wall1_s"))
            if c0 is None:
                continue
            name = "robots" if comm == "robot" else comm
            d = s["cpu_us_per_tick_in_window"]
            d[name] = d.get(name, 0.0) + 1e6 * (c1 - c0) / cam["ticks"]
    s["cpu_user_us_per_tick"] = 1e6 * (after.ru_utime - before.ru_utime) / ticks
    s["cpu_sys_us_per_tick"] = 1e6 * (after.ru_stime - before.ru_stime) / ticks
    s["ctx_switches_per_tick"] = ((after.ru_nvcsw - before.ru_nvcsw) +
                                  (after.ru_nivcsw - before.ru_nivcsw)) / ticks
    return s


def bench_camera(repeat):
    """The camera scenario with and without its camera: speed and CPU per process."""
    cam = os.path.join(ROOT, "tests", "integration", "scenarios", "camera.yaml")
    with open(cam) as f:
        text = f.read()
    nocam = os.path.join(ROOT, "build", "bench-runs", "camera_nocam.yaml")
    os.makedirs(os.path.dirname(nocam), exist_ok=True)
    with open(nocam, "w") as f:
        f.write(re.sub(r"(?ms)^camera:.*", "", text).replace("name: camera", "name: camera_nocam"))
    order = ["arena", "robots", "cc", "camera", "lcm-logger"]
    print("bench: %s at SPEED=max on %d cores, %d runs each; CPU per process in us per tick "
          "(user + kernel)" % (os.path.relpath(cam), os.cpu_count(), repeat))
    print("  scenario       x real time  " + "  ".join("%10s" % n for n in order)
          + "   slowest     log ticks")
    result = {}
    for label, path in (("without camera", nocam), ("with camera", cam)):
        runs = []
        for i in range(repeat):
            s = one_run(path, None, per_process=True)
            c = s["cpu_us_per_tick_by_process"]
            slowest = max(c, key=c.get)
            # ticks + 3: tick 0 may be sent again while the processes start (every 0.2 s)
            log_ok = s.get("log_ticks_recorded", 0) >= s["ticks"] + 3
            print("  %-14s %11.1f  %s   %-10s  %d/%d%s" % (
                label, s["realtime_factor"],
                "  ".join("%10s" % ("%.1f" % c[n] if n in c else "-") for n in order), slowest,
                s.get("log_ticks_recorded", 0), s["ticks"] + 3, "" if log_ok else "  INCOMPLETE"))
            runs.append(s)
        rtf = [s["realtime_factor"] for s in runs]
        med = {n: statistics.median(s["cpu_us_per_tick_by_process"].get(n, 0) for s in runs)
               for n in order}
        result[label] = (statistics.median(rtf), med)
        print("  %-14s %11.1f  %s   (median)" % (
            label, statistics.median(rtf), "  ".join("%10.1f" % med[n] for n in order)))
        if label == "with camera":
            steady = [s for s in runs if "camera_steady" in s]
    (r0, _), (r1, m1) = result["without camera"], result["with camera"]
    lockstep = {n: m1[n] for n in order if n not in ("lcm-logger",)}
    print("camera: median %.1fx real time with the camera, %.1fx without (%.0f%%); the camera used "
          "%.1f us of CPU per tick, the slowest process (%s) %.1f us (whole processes, start-up "
          "included)" % (
              r1, r0, 100 * r1 / r0, m1["camera"], max(lockstep, key=lockstep.get),
              max(lockstep.values())))
    if not steady:
        print("camera: no steady-state figures (build/bin/camera did not write FTB_CAMERA_STATS)")
        return
    # Steady state: from the camera's first ack of tick 0 (its start-up done) to the
    # end; the camera's figure is its own CLOCK_PROCESS_CPUTIME_ID over that window,
    # the others' their schedstat over the same window (interpolated between samples).
    print("steady state, after tick 0 (us of CPU per tick; camera: its own clock_gettime, split "
          "into render + detect + output + bus/acks; others: schedstat over the same window):")
    print("  run   ticks  frames      arena     robots         cc     camera  = render  detect  "
          "output     bus   render/frame  detect/frame")
    for i, s in enumerate(steady):
        cam, w = s["camera_steady"], s["cpu_us_per_tick_in_window"]
        print("  %3d  %6d  %6d  %9.1f  %9.1f  %9.1f  %9.1f  %7.1f %7.1f %7.1f %7.1f  %10.1f us  "
              "%9.1f us" % (
                  i + 1, cam["ticks"], cam["frames"], w.get("arena", 0), w.get("robots", 0),
                  w.get("cc", 0), cam["cpu_us_per_tick"], cam["render_us_per_tick"],
                  cam["detect_us_per_tick"], cam["output_us_per_tick"], cam["bus_us_per_tick"],
                  cam["render_us_per_frame"], cam["detect_us_per_frame"]))
    med = lambda f: statistics.median(f(s) for s in steady)
    ca = med(lambda s: s["camera_steady"]["cpu_us_per_tick"])
    ar = med(lambda s: s["cpu_us_per_tick_in_window"].get("arena", 0))
    print("camera steady state: median %.1f us of CPU per tick against the arena's %.1f over the "
          "same window (%.0f%%)" % (ca, ar, 100 * ca / ar if ar else float("nan")))


def bench_signing(scenario, duration, repeat):
    """What signing every message costs (common/bus_auth.h): signed and --unsigned runs of the
    scenario side by side (interleaved, so both see the same machine), and the cost per message
    (build/bin/bench-auth)."""
    print("signing: %d signed and %d unsigned runs, interleaved" % (repeat, repeat))
    got = {"signed": [], "unsigned": []}
    for i in range(repeat):
        for label, extra in (("signed", ()), ("unsigned", ("--unsigned",))):
            s = one_run(scenario, duration, extra=extra)
            got[label].append(s)
            print("  %3d  %-8s  %11.1fx real time  %6.1f us/tick  bad messages %d" % (
                i + 1, label, s["realtime_factor"], s["time_per_tick_us"]["total"], s["bad_messages"]))
    med = {k: statistics.median(s["realtime_factor"] for s in v) for k, v in got.items()}
    per_tick = {k: statistics.median(s["time_per_tick_us"]["total"] for s in v) for k, v in got.items()}
    msgs = got["signed"][0]
    print("signing: median %.1fx real time signed, %.1fx unsigned (%+.1f%%); %.1f vs %.1f us of wall time "
          "per tick (%+.1f us per tick, %d robots)" % (
              med["signed"], med["unsigned"], 100 * (med["signed"] / med["unsigned"] - 1),
              per_tick["signed"], per_tick["unsigned"], per_tick["signed"] - per_tick["unsigned"],
              len(msgs["robots"])))
    ba = os.path.join(ROOT, "build", "bin", "bench-auth")
    if os.access(ba, os.X_OK):
        sys.stdout.flush()
        subprocess.run([ba])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "default.yaml"))
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--duration", type=float)
    ap.add_argument("--camera", action="store_true",
                    help="the camera scenario with and without the camera, CPU per process")
    a = ap.parse_args()
    if a.camera:
        return bench_camera(a.repeat)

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
    bench_signing(a.scenario, a.duration, a.repeat)
    bp = os.path.join(ROOT, "build", "bin", "bench-physics")
    if os.access(bp, os.X_OK):
        print("physics alone (%s):" % os.path.relpath(bp))
        sys.stdout.flush()
        subprocess.run([bp, "10"])


if __name__ == "__main__":
    main()

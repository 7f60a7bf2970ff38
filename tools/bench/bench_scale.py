#!/usr/bin/env python3
"""Scale benchmark (make bench-scale): the real-time factor against the number
of robots, in both process layouts, beside the bare lockstep protocol.

    tools/bench/bench_scale.py [--robots 1,3,10,20,50,100,200] [--duration S] [--repeat K]
                         [--one-process-only-above N] [--no-plot] [--experiments LIST|all [--no-grid]]
                         [--goals-only] [--goal-duration S] [--baseline DIR]

For each N it makes a scenario of N robots on a 600 mm grid, each driving
300 mm squares (grid_scenario()), and runs it through the real launcher
(tools/launch/run.py: real LCM on a private bus, lcm-logger recording, the ODE
arena) at SPEED=max for --duration simulated seconds, once with all robots
in one process and once with a process per robot (not above
--one-process-only-above, default 100), then the bare protocol of the same
N (the same limit): build/bin/bench-lockstep, an arena that publishes SIM_TICK of the same
shape and waits for every ack, and N echo participants (one process each)
plus a command center echo, no physics and no control (and, last on the
line, the same with one echo process for all robots). One line per N:

    robots  50  one-process  23.1x  process-per-robot  10.4x  bare-protocol  38.0x  physics 41 %  protocol 35 %

and, with the same scenario, the in-process batch mode (build/bin/batch: the
arena, the robots' firmware and the command center in one process, no bus;
the same truth hash) as "in-process", with its CPU factor (simulated time
over the CPU time it used, which a loaded machine changes less than the
wall time). Then issue 26's two batch goals, each beside its figure: the
50-robot paper 002 run (tools/exp/exp_002.py's generator, N = 50, seed 1, 1 ms
tick, 1 ms radio) in one process and over LCM (with the CPU of each process
a tick and the size of its bus.lcmlog per simulated second, beside the goals
of >= 10x and <= 0.5 MB/s; --baseline DIR runs it first on another built
checkout, the code before a change, so both figures come from one
benchmark), and the largest kinematic run the robot ids allow (200 robots:
ids are 8-bit and SCN_MAX_ROBOTS is 200, so the goal's 1000 cannot be run)
with its cost per robot-step.

--experiments LIST (make bench-scale EXP=all, or EXP=exp-002,exp-004) then
times each make exp-* target (in one process, the experiments' default)
beside issue 26's goals: make exp-002 in <= 3 min, every other in <= 5 min
(--no-grid: only that). Each target's output goes to a log beside the
benchmark's scenarios.

physics and protocol: shares of the one-process run's wall time per tick
(summary.json time_per_tick_us: physics, publish_and_wait_for_acks); a
second line gives the CPU each process of that run used per tick (user +
kernel, /proc schedstat: less sensitive to the machine's load than wall
time; the lockstep processes share one core, lcm-logger has the other). With
--repeat K each figure is the best of K runs. Wall times depend on what
else the machine runs: the load average (uptime) is printed before and
after. Writes scale.png (log axes) with build/venv's matplotlib into
runs/<time>-bench-scale/ (--png elsewhere; DOCS_IMG=1, make docs-img: into
the tracked docs/img/scale.png).
"""
import argparse
import json
import math
import os
import re
import resource
import signal
import subprocess
import sys
import time

sys.path[:0] = [os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), d) for d in ("launch", "log", "bench")]
import bench  # noqa: E402  (tools/bench/bench.py: one run through the launcher, CPU per process)
import run as launcher  # noqa: E402  (tools/launch/run.py: private bus, CPU placement, child set-up)

ROOT = launcher.ROOT
BIN = launcher.BIN
OUT = os.path.join(ROOT, "build", "bench-runs", "scale")
GRID_MM = 600      # start poses on a 600 mm grid
ODE_GOALS = {20: 50, 50: 20, 200: 5}   # issue 26: ODE robots in one process, x real time
SIDE_MM = 300      # each robot drives 300 mm squares


def grid_scenario(n, folder=OUT, name=None, duration_s=60, squares=4, seed=1, goal="tasks", substep_ms=5):
    """Write a scenario of n robots (ids 1..n) on a GRID_MM grid, each driving
    `squares` squares of SIDE_MM (straight, turn 90 deg left) inside its own
    grid cell, in a walled arena just big enough; return its path. goal:
    "tasks" or "duration" (a run cut short on purpose). substep_ms: the ODE
    step, 5 by default (2 a tick; tests/unit/test_physics.c
    test_substep_accuracy and it_scale.py test_substep_square bound what it
    costs in accuracy against 1 and 2 ms)."""
    name = name or "scale%d" % n
    cols = int(math.ceil(math.sqrt(n)))
    rows = int(math.ceil(n / cols))
    lines = ["# %d robots on a %d mm grid, each driving %d mm squares (tools/bench/bench_scale.py)"
             % (n, GRID_MM, SIDE_MM),
             "name: %s" % name, "seed: %d" % seed, "duration_s: %g" % duration_s, "goal: %s" % goal,
             "arena: {x_mm: [0, %d], y_mm: [0, %d], walls: true, substep_ms: %g}"
             % (cols * GRID_MM, rows * GRID_MM, substep_ms), "robots:"]
    for i in range(n):
        x, y = 150 + GRID_MM * (i % cols), 150 + GRID_MM * (i // cols)
        lines += ["  - id: %d" % (i + 1),
                  "    start: {x_mm: %d, y_mm: %d, theta_deg: 0}" % (x, y),
                  "    tasks_repeat: %d" % squares,
                  "    tasks: [{straight_mm: %d}, {rotate_deg: 90}]" % SIDE_MM]
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, name + ".yaml")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def load():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def full_run(path, per, duration, root=None):
    """One run through the launcher (tools/bench/bench.py's one_run; root: another
    checkout's): summary.json, with each process's CPU per tick for the
    one-process layout (sampling a hundred processes would load the machine)
    and the log's size, or None with why."""
    try:
        return bench.one_run(path, duration, per_process=per == 0, extra=("--robots-per-process", str(per)),
                             root=root), None
    except SystemExit as e:
        return None, str(e.code).strip().splitlines()[-1:]


def bare_run(path, ids, duration, per=1):
    """The bare protocol: bench-lockstep's arena, echo processes of `per` robots
    each (0: one for all) and the command center's echo, on a private bus; the
    arena's JSON, or None with why."""
    url, reservation = launcher.reserve_private_bus()
    url += "&recv_buf_size=4194304"      # as the launcher gives its processes
    ids = list(ids)
    groups = [ids[k:k + (per or len(ids))] for k in range(0, len(ids), per or len(ids))]
    names = ["R%02d" % g[0] if len(g) == 1 else "R%02d-R%02d" % (g[0], g[-1]) for g in groups]
    env = dict(os.environ, FTB_RUN_ID=str(launcher.new_run_id()),
               FTB_ACK_OWNERS=";".join("%s=%s" % (nm, ",".join(map(str, g))) for nm, g in zip(names, groups)))
    common = ["--scenario", path, "--lcm", url]
    tool = os.path.join(BIN, "bench-lockstep")
    setup = launcher.child_setup(launcher.SIM_CPUS, signal.SIGTERM, os.getpid())
    procs = []
    try:
        for g in groups:
            procs.append(subprocess.Popen([tool, "echo", "--id", ",".join(map(str, g))] + common, env=env,
                                          preexec_fn=setup, stderr=subprocess.DEVNULL))
        procs.append(subprocess.Popen([tool, "cc"] + common, env=env, preexec_fn=setup,
                                      stderr=subprocess.DEVNULL))
        arena = subprocess.run([tool, "arena", "--duration", str(duration)] + common, env=env,
                               preexec_fn=setup, capture_output=True, text=True, timeout=600)
    finally:
        for p in procs:
            try:
                p.wait(5)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        reservation.close()
    if arena.returncode:
        return None, "exit %d: %s" % (arena.returncode, arena.stderr.strip()[-200:])
    return json.loads(arena.stdout), None


def batch_run(path, duration):
    """The scenario in one process (build/bin/batch, no log): its summary.json with cpu_s (user + system
    time of the run) and cpu_factor (simulated s per CPU s), or None with why."""
    out = os.path.join(OUT, "batch-summary-%d.json" % os.getpid())
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run([os.path.join(BIN, "batch"), "--scenario", path, "--duration", str(duration), "--summary", out,
                        "--quiet"], capture_output=True, text=True, timeout=3600)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode not in (0, 1) or not os.path.exists(out):
        return None, "exit %d: %s" % (p.returncode, p.stderr.strip()[-200:])
    with open(out) as f:
        s = json.load(f)
    os.unlink(out)
    s["cpu_s"] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    s["cpu_factor"] = s["sim_time_s"] / s["cpu_s"] if s["cpu_s"] > 0 else None
    return s, None


def goals(a):
    """Issue 26's batch goals, each figure beside its goal."""
    sys.path.insert(0, os.path.join(ROOT, "tools", "exp"))
    import exp_002
    os.makedirs(OUT, exist_ok=True)
    dur = a.goal_duration
    path = os.path.join(OUT, "paper002_n50_s1_r1.yaml")
    with open(path, "w") as f:
        f.write(exp_002.scenario_text(50, 1, "diamond", True, tick_ms=1, radio_ms=1))
    b, why = batch_run(path, dur)
    base, why_base = None, None
    if a.baseline and not a.no_bus_goal:   # the same run on another checkout, just before ours
        base, why_base = full_run(path, 0, dur, root=a.baseline)
        print("goal: paper 002, 50 robots, over LCM, the robots in one process, BASELINE %s: %s, %s, log %s "
              "[goals >= 10x, <= 0.5 MB/s]%s" % (a.baseline, fmt(base and base["rtf"]).strip(),
                                                  cpu_line(base), log_rate(base), "" if base else "  (%s)" % why_base),
              flush=True)
    bus, why_bus = full_run(path, 0, dur) if not a.no_bus_goal else (None, "skipped (--no-bus-goal)")
    print("goal: paper 002, 50 robots, 1 ms tick, 1 ms radio, %g s: in one process %s (CPU %s, %.0f us of CPU a tick) "
          "[goal >= 100x]; over LCM, the robots in one process %s [goal >= 10x], %s, log %s [goal <= 0.5 MB/s]%s"
          % (dur, fmt(b and b["realtime_factor"]).strip(), fmt(b and b["cpu_factor"]).strip(),
             1e6 * b["cpu_s"] / b["ticks"] if b else 0, fmt(bus and bus["rtf"]).strip(), cpu_line(bus),
             log_rate(bus), "" if b and bus else "  (%s)" % (why or why_bus)), flush=True)
    n = 200
    text = open(grid_scenario(n, name="kin%d" % n, goal="duration", duration_s=dur)).read()
    text = re.sub(r", substep_ms: [0-9.]+", "", text) + "physics: {engine: kinematic, step_ms: 1}\n"
    path = os.path.join(OUT, "kin%d.yaml" % n)
    with open(path, "w") as f:
        f.write(text)
    k, why = batch_run(path, dur)
    per_step = 1e6 * k["cpu_s"] / k["ticks"] / n if k else 0   # CPU: what the machine's load changes least
    print("goal: %d robots on the kinematic engine (10 ms tick, 1 ms steps), %g s: in one process %s (CPU %s), "
          "%.2f us of CPU a robot-step [goal: 1000 robots >= 10x, i.e. <= 1 us a robot-step; ids are 8-bit and "
          "SCN_MAX_ROBOTS %d, so 1000 cannot run; Kilombo: 1000 Kilobots at 100x]%s"
          % (n, dur, fmt(k and k["realtime_factor"]).strip(), fmt(k and k["cpu_factor"]).strip(), per_step,
             n, "" if k else "  (%s)" % why), flush=True)
    return {"paper002_n50": {"batch": b and b["realtime_factor"], "batch_cpu": b and b["cpu_factor"],
                             "bus": bus and bus["rtf"],
                             "bus_log_mb_per_s": bus and bus["log_bytes"] and bus["log_bytes"] / 1e6 / bus["sim_time_s"],
                             "bus_cpu_us_per_tick": bus and bus.get("cpu_us_per_tick_by_process"),
                             "baseline": base and {"root": a.baseline, "bus": base["rtf"],
                                                   "log_mb_per_s": base["log_bytes"] and
                                                   base["log_bytes"] / 1e6 / base["sim_time_s"],
                                                   "cpu_us_per_tick": base.get("cpu_us_per_tick_by_process")}},
            "kin200": {"batch": k and k["realtime_factor"], "batch_cpu": k and k["cpu_factor"],
                       "us_per_robot_step": per_step}}


def log_rate(s):
    """bus.lcmlog's size per simulated second of a run's summary (bench.one_run's log_bytes)."""
    if not s or not s.get("log_bytes"):
        return "-"
    return "%.2f MB per simulated s (%.0f B a tick)" % (s["log_bytes"] / 1e6 / s["sim_time_s"], s["log_bytes"] / s["ticks"])


def cpu_line(s):
    """The CPU each process of a run used per tick (bench.one_run's per-process figures)."""
    cpu = (s or {}).get("cpu_us_per_tick_by_process") or {}
    return "CPU us/tick " + " ".join("%s %.0f" % (k, cpu[k]) for k in ("arena", "robots", "cc", "lcm-logger")
                                     if k in cpu) if cpu else "CPU -"


def best(runs, key):
    got = [r[key] for r in runs if r]
    return max(got) if got else None


def fmt(x):
    return ("%6.1fx" if x is None or x >= 1 else "%6.2fx") % x if x is not None else "  fails"


def plot(rows, png, substep_ms):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for key, label, style in (("batch", "in-process batch mode (no bus)", "D-"),
                              ("one", "one process for all robots", "o-"),
                              ("per", "a process per robot", "s-"),
                              ("bare", "bare protocol, N echo processes (no physics)", "^--"),
                              ("bare1", "bare protocol, one echo process", "v:")):
        pts = [(r["n"], r[key]) for r in rows if r.get(key)]
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], style, label=label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.axhline(1, color="grey", lw=0.8)
    ax.set_xlabel("robots")
    ax.set_ylabel("x real time (SPEED=max)")
    ax.set_title("make bench-scale (ours; substep %g ms; load %s at the start)" % (substep_ms, rows[0]["load"]),
                 fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=100)


# Issue 26: every make exp-* in <= 5 min, make exp-002 in <= 3 min (the experiments' runs in one process)
EXPERIMENTS = ["exp-000", "exp-000-kin", "exp-001", "exp-001:KIN=1", "exp-002", "exp-002-kin", "exp-003", "exp-004",
               "exp-004:KIN=1", "exp-drift", "exp-grid"]
EXP_GOAL_S = {"exp-002": 180}


def experiments(names):
    """Time each make target (TARGET or TARGET:VAR=value) beside its goal; [(name, wall s, exit)]."""
    out = []
    os.makedirs(OUT, exist_ok=True)
    for name in names:
        target, _, var = name.partition(":")
        log = os.path.join(OUT, "%s.log" % name.replace(":", "_").replace("=", ""))
        t0, load0 = time.monotonic(), load()
        with open(log, "w") as f:
            rc = subprocess.call(["make", "--no-print-directory", "-C", ROOT, target] + ([var] if var else []),
                                 stdout=f, stderr=subprocess.STDOUT)
        wall = time.monotonic() - t0
        goal = EXP_GOAL_S.get(name, 300)
        print("make %-18s %3d min %02d s, exit %d, load %s -> %s  [goal <= %d min: %s]  (its output: %s)" % (
            name.replace(":", " "), wall // 60, wall % 60, rc, load0, load(), goal // 60,
            "met" if wall <= goal else "missed", os.path.relpath(log, ROOT)), flush=True)
        out.append({"name": name, "wall_s": round(wall, 1), "exit": rc, "goal_s": goal})
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--robots", default="1,3,10,20,50,100,200", help="robot counts, comma separated")
    ap.add_argument("--duration", type=float, default=4.0, help="simulated seconds per run (default 4)")
    ap.add_argument("--repeat", type=int, default=1, help="runs per figure, the best kept (default 1)")
    ap.add_argument("--one-process-only-above", type=int, default=100, metavar="N",
                    help="above N robots only the one-process layout (default 100)")
    ap.add_argument("--substep-ms", type=float, default=5, help="the scenarios' ODE substep (default 5)")
    ap.add_argument("--no-plot", action="store_true", help="do not write scale.png")
    ap.add_argument("--png", default=None,
                    help="figure path (default runs/<time>-bench-scale/scale.png; docs/img/scale.png with DOCS_IMG=1)")
    ap.add_argument("--goal-duration", type=float, default=10.0,
                    help="simulated seconds of each goal run (default 10)")
    ap.add_argument("--no-goals", action="store_true", help="skip issue 26's goal runs")
    ap.add_argument("--goals-only", action="store_true", help="only issue 26's goal runs (no robot-count lines)")
    ap.add_argument("--no-bus-goal", action="store_true", help="skip the 50-robot paper 002 run over LCM")
    ap.add_argument("--baseline", metavar="DIR", default=None,
                    help="also run the 50-robot paper 002 goal over LCM with DIR's launcher and build (another "
                         "checkout, built: e.g. the code before a change), just before ours, in the same benchmark")
    ap.add_argument("--experiments", metavar="LIST", default=None,
                    help="also time these make targets (comma list, TARGET or TARGET:VAR=value; 'all': %s) beside "
                         "issue 26's goals (exp-002 <= 3 min, the others <= 5 min)" % ",".join(EXPERIMENTS))
    ap.add_argument("--no-grid", action="store_true", help="skip the robot-count lines and the goal runs "
                                                           "(with --experiments: only time the experiments)")
    a = ap.parse_args()
    exps = EXPERIMENTS if a.experiments == "all" else [x for x in (a.experiments or "").split(",") if x]
    bad = [x for x in exps if x.partition(":")[0] not in {e.partition(":")[0] for e in EXPERIMENTS}]
    if bad:
        launcher.fail("--experiments: %s not one of %s" % (", ".join(bad), ",".join(EXPERIMENTS)), 2)
    if a.no_grid:
        print("bench-scale: the experiments only, load %s" % load(), flush=True)
        timed = experiments(exps)
        with open(os.path.join(OUT, "experiments.json"), "w") as f:
            json.dump(timed, f, indent=1)
        return
    try:
        ns = [int(x) for x in a.robots.split(",")]
        if not ns or min(ns) < 1 or max(ns) > 200:
            raise ValueError
    except ValueError:
        launcher.fail("--robots: '%s' is not a comma list of robot counts in 1..200" % a.robots, 2)
    if a.goals_only:
        ns = []
    if a.baseline and not os.path.exists(os.path.join(a.baseline, "build", "bin", "arena")):
        launcher.fail("--baseline %s: no build/bin/arena there (a checkout built with make build)" % a.baseline, 2)
    if not (0 < a.duration <= 600) or a.repeat < 1:
        launcher.fail("--duration must be in (0, 600] s and --repeat >= 1", 2)
    t_start = time.monotonic()
    print("bench-scale: %g s simulated per run, best of %d, SPEED=max, ODE substep %g ms, %d cores, load %s"
          % (a.duration, a.repeat, a.substep_ms, os.cpu_count(), load()), flush=True)
    rows = []
    for n in ns:
        path = grid_scenario(n, substep_ms=a.substep_ms)
        row = {"n": n, "load": load()}
        one = [full_run(path, 0, a.duration) for _ in range(a.repeat)]
        batch = [batch_run(path, a.duration) for _ in range(a.repeat)]
        per = ([full_run(path, 1, a.duration) for _ in range(a.repeat)]
               if n <= a.one_process_only_above else [])
        bare = ([bare_run(path, range(1, n + 1), a.duration) for _ in range(a.repeat)]
                if n <= a.one_process_only_above else [])
        bare1 = [bare_run(path, range(1, n + 1), a.duration, per=0) for _ in range(a.repeat)]
        for label, runs in (("in-process", batch), ("one-process", one), ("process-per-robot", per), ("bare", bare),
                            ("bare, one echo process", bare1)):
            for r, why in runs:
                if r is None:
                    print("  robots %d %s: failed: %s" % (n, label, why), flush=True)
        row["one"] = best([r for r, _ in one], "realtime_factor")
        row["batch"] = best([r for r, _ in batch], "realtime_factor")
        row["batch_cpu"] = best([r for r, _ in batch], "cpu_factor")
        row["per"] = best([r for r, _ in per], "realtime_factor")
        row["bare"] = best([r for r, _ in bare], "realtime_factor")
        row["bare1"] = best([r for r, _ in bare1], "realtime_factor")
        fastest = max((r for r, _ in one if r), key=lambda r: r["realtime_factor"], default=None)
        shares = ""
        if fastest:
            t = fastest["time_per_tick_us"]
            shares = "  physics %2.0f %%  protocol %2.0f %%" % (100 * t["physics"] / t["total"],
                                                             100 * t["publish_and_wait_for_acks"] / t["total"])
            row["tick_us"] = t
            row["cpu_us"] = fastest.get("cpu_us_per_tick_by_process", {})
        rows.append(row)
        goal = ODE_GOALS.get(n)
        print("robots %4d  in-process %s (CPU %s)  one-process %s%s  process-per-robot %s  bare-protocol %s%s  "
              "(bare, one echo process %s)" % (
                  n, fmt(row["batch"]), fmt(row["batch_cpu"]).strip(), fmt(row["one"]),
                  " [ODE goal >= %dx]" % goal if goal else "",
                  fmt(row["per"]) if n <= a.one_process_only_above else "      -",
                  fmt(row["bare"]) if n <= a.one_process_only_above else "      -", shares, fmt(row["bare1"]).strip()), flush=True)
        cpu = row.get("cpu_us", {})
        if cpu:
            print("             one-process CPU us/tick: %s" % "  ".join(
                "%s %.0f" % (k, cpu[k]) for k in ("arena", "robots", "cc", "lcm-logger") if k in cpu), flush=True)
    extra = goals(a) if not a.no_goals else {}
    timed = experiments(exps)
    print("bench-scale: %.0f s wall, load %s at the end" % (time.monotonic() - t_start, load()))
    with open(os.path.join(OUT, "scale.json"), "w") as f:
        json.dump({"rows": rows, "goals": extra, "experiments": timed}, f, indent=1)
    if not a.no_plot and rows:
        if a.png is None:
            import datetime
            a.png = (os.path.join(ROOT, "docs", "img", "scale.png") if os.environ.get("DOCS_IMG") == "1" else
                     os.path.join(ROOT, "runs", datetime.datetime.now().strftime("%Y%m%d-%H%M%S") + "-bench-scale",
                                  "scale.png"))
        os.makedirs(os.path.dirname(os.path.abspath(a.png)), exist_ok=True)
        plot(rows, a.png, a.substep_ms)
        print("bench-scale: wrote %s" % os.path.relpath(a.png, ROOT))


if __name__ == "__main__":
    main()

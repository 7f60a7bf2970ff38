from itest import ROOT, HERE, RUNS, check, run, scn  # noqa: F401
# Integration tests of scale (issue 13): 200 robots in one process, the same
# run in both process layouts at 20 robots, the substep bench-scale uses, a
# run over two hosts (network namespaces). Speed is printed by make
# bench-scale, never asserted here.
import json
import math
import os
import re
import subprocess
import sys

from bench_scale import grid_scenario   # tools/ is on the path through itest


def test_200_robots():
    """200 robots (ids 1..200) in one process, 2 s: every tick acked, every robot reports and drives its square."""
    path = grid_scenario(200, folder=RUNS, name="scale200_test", duration_s=2, goal="duration")
    rc, out, err, run_dir, s = run(path, timeout=600)
    check(rc == 0 and s is not None and s["result"] == "ok",
          "200 robots, one process: exit %d, %s %s" % (rc, s and s["end_reason"], err.strip()[-300:] if rc else ""))
    if not s:
        return
    heard = [r for r in s["robots"] if r["odom_error_mm"] is not None]
    moved = [r for r in s["robots"] if r["true_end"][0] > 150 + 40 + 600 * ((r["id"] - 1) % 15)]
    check(len(s["robots"]) == 200 and len(heard) == 200,
          "200 robots in the summary, each heard (a status): %d of %d" % (len(heard), len(s["robots"])))
    check(len(moved) == 200, "every robot drove > 40 mm along its first side in 2 s: %d of 200" % len(moved))
    check(s["ticks"] == 200 and s["bad_messages"] == 0 and s["log_ticks_recorded"] >= s["ticks"],
          "200 ticks, no bad message, the log holds every tick: ticks %d, bad %d, logged %d"
          % (s["ticks"], s["bad_messages"], s["log_ticks_recorded"]))
    print("    %.1fx real time, %.0f us per tick (physics %.0f)" % (
        s["realtime_factor"], s["time_per_tick_us"]["total"], s["time_per_tick_us"]["physics"]))


def test_scale_layouts_agree():
    """20 robots, 3 s: one process for all, a process per robot, a repeat and ODE on two threads give one truth hash."""
    path = grid_scenario(20, folder=RUNS, name="scale20_test", duration_s=3, goal="duration")
    hashes = {}
    for per, threads in (("0", "1"), ("1", "1"), ("0", "1"), ("0", "2")):
        rc, out, err, run_dir, s = run(path, "--robots-per-process", per, timeout=600,
                                       env={"FTB_ODE_THREADS": threads})
        check(rc == 0 and s is not None and s["ticks"] == 300 and "ODE steps on one thread" not in err,
              "20 robots, --robots-per-process %s, FTB_ODE_THREADS=%s: exit %d, %s ticks"
              % (per, threads, rc, s and s["ticks"]))
        if s:
            hashes.setdefault("per %s, threads %s" % (per, threads), []).append(s["truth_hash"])
    got = [h for v in hashes.values() for h in v]
    check(len(got) == 4 and len(set(got)) == 1,
          "one truth hash in both layouts, on a repeat and with ODE on two threads: %s" % hashes)


def test_substep_square():
    """The default scenario at a 5 ms ODE substep (bench-scale's) ends within 1 mm of the 2 ms run; odometry within 1 mm of the truth."""
    with open(os.path.join(ROOT, "scenarios", "default.yaml")) as f:
        text = f.read()
    ends = {}
    for ms in (2, 5):
        path = os.path.join(RUNS, "default_substep%d.yaml" % ms)
        with open(path, "w") as f:
            f.write(text.replace("substep_ms: 2 ", "substep_ms: %d " % ms).replace("name: default",
                                                                              "name: default_substep%d" % ms))
        rc, out, err, run_dir, s = run(path)
        check(rc == 0 and s is not None and all(r["tasks_done"] == 8 for r in s["robots"]),
              "substep %d ms: exit %d, every robot 8/8 tasks" % (ms, rc))
        if not s:
            return
        ends[ms] = {r["id"]: r for r in s["robots"]}
        print("    substep %d ms: %.0f us of physics per tick" % (ms, s["time_per_tick_us"]["physics"]))
    for rid, r in ends[5].items():
        d = math.hypot(r["true_end"][0] - ends[2][rid]["true_end"][0], r["true_end"][1] - ends[2][rid]["true_end"][1])
        check(d < 1.0 and r["odom_error_mm"] < 1.0,
              "R%02d at 5 ms: true end %.2f mm from the 2 ms run's, odometry %.2f mm from the truth (2 ms: %.2f)"
              % (rid, d, r["odom_error_mm"], ends[2][rid]["odom_error_mm"]))


def veth_tx_packets(ns, dev):
    """Packets sent by dev in namespace ns (ip -s link), or None."""
    p = subprocess.run(["ip", "-n", ns, "-s", "-j", "link", "show", dev], capture_output=True, text=True)
    try:
        return json.loads(p.stdout)[0]["stats64"]["tx"]["packets"]
    except (ValueError, LookupError, TypeError):
        return None


def test_two_hosts():
    """Two hosts made as network namespaces joined by a veth (udpm ttl=1): arena, command center and logger in one, the robots in the other; the truth hash of one host, in both layouts."""
    tool = os.path.join(ROOT, "tools", "launch", "netns_pair.sh")
    name, n = "it%d" % (os.getpid() % 100000), 20 + os.getpid() % 200
    up = subprocess.run([tool, "up", name, str(n)], capture_output=True, text=True)
    if up.returncode:
        print("  SKIP two hosts: cannot make network namespaces here (%s)" % up.stderr.strip()[-200:])
        return
    try:
        path = os.path.join(ROOT, "scenarios", "default.yaml")
        rc, out, err, run_dir, alone = run(path)
        check(rc == 0 and alone is not None, "one host: exit %d" % rc)
        url = "udpm://239.255.%d.%d:%d?ttl=1" % (n, 1 + os.getpid() % 250, 20000 + os.getpid() % 30000)
        for per in ("0", "1"):
            before = veth_tx_packets(name + "-robots", "vr" + name)
            p = subprocess.run(["ip", "netns", "exec", name + "-sim", sys.executable,
                                os.path.join(ROOT, "tools", "launch", "run.py"), path, "--speed", "max", "--quiet",
                                "--no-plots", "--lcm-url", url, "--robots-netns", name + "-robots",
                                "--robots-per-process", per, "--runs-dir", RUNS],
                               capture_output=True, text=True, timeout=300)
            m = re.search(r"^run folder: (.*)$", p.stdout, re.M)
            s = json.load(open(os.path.join(m.group(1), "summary.json"))) if m else None
            sent = veth_tx_packets(name + "-robots", "vr" + name)
            check(p.returncode == 0 and s is not None and s["result"] == "ok",
                  "two hosts, --robots-per-process %s: exit %d %s" % (per, p.returncode, p.stderr.strip()[-300:]))
            if not (s and alone):
                continue
            check(s["truth_hash"] == alone["truth_hash"],
                  "two hosts, --robots-per-process %s: truth hash %s == one host's %s" % (
                      per, s["truth_hash"], alone["truth_hash"]))
            # every ack of the robots crossed the veth (plus their statuses)
            check(before is not None and sent is not None and sent - before >= s["ticks"],
                  "the robots' side sent %s packets over the veth (>= %d ticks)" % (
                      sent - before if sent is not None and before is not None else None, s["ticks"]))
            print("    two hosts, --robots-per-process %s: %.0fx real time (one host: %.0fx), %d ticks" % (
                per, s["realtime_factor"], alone["realtime_factor"], s["ticks"]))
    finally:
        subprocess.run([tool, "down", name], capture_output=True)


def test_every_subscription_filtered():
    """No program subscribes past bus_subscribe(): a plain lcm_subscribe() beside it would have its channel dropped by the socket filter."""
    skip = {os.path.join("common", "bus_filter.c"),        # the one call
            os.path.join("tools", "log", "logger_unbounded.c")}   # lcm-logger's shim: wraps lcm_subscribe itself
    found = []
    for top in ("common", "sim", "host", "firmware", "tools"):
        for folder, _, files in os.walk(os.path.join(ROOT, top)):
            for f in files:
                rel = os.path.relpath(os.path.join(folder, f), ROOT)
                if f.endswith((".c", ".cpp", ".h")) and rel not in skip:
                    with open(os.path.join(ROOT, rel), errors="replace") as fh:
                        found += ["%s:%d" % (rel, n) for n, line in enumerate(fh, 1) if "lcm_subscribe(" in line
                                  and not line.lstrip().startswith(("*", "/*", "//"))]   # code, not comments
    check(not found, "every subscription goes through bus_subscribe(): plain lcm_subscribe() at %s"
          % (found or "none"))


TESTS = [test_200_robots, test_scale_layouts_agree, test_substep_square, test_two_hosts,
         test_every_subscription_filtered]

if __name__ == "__main__":
    print("usage: it_scale is a module of tests/integration/run_all.py: "
          "run_all.py 200_robots scale_layouts_agree substep_square two_hosts every_subscription_filtered")

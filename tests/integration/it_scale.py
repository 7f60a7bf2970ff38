from itest import ROOT, HERE, RUNS, check, run, scn  # noqa: F401
# Integration tests of scale (issue 13): 200 robots in one process, the same
# run in both process layouts at 20 robots, the substep bench-scale uses, a
# run over two hosts (network namespaces). Speed is printed by make
# bench-scale, never asserted here.
import json
import math
import os
import re
import signal
import subprocess
import sys
import time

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
            os.path.join("common", "shim", "logger_unbounded.c")}   # lcm-logger's shim: wraps lcm_subscribe itself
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


VENV_PY = os.path.join(ROOT, "build", "venv", "bin", "python")   # with the PyPI lcm wheel (replay, viewer)


def paper002_n50(name, duration_s):
    """The 50-robot paper 002 case of make bench-scale's goal (exp_002.py's generator, seed 1, 1 ms tick,
    1 ms radio, kinematic engine) as a scenario of duration_s; its path."""
    sys.path.insert(0, os.path.join(ROOT, "tools", "exp"))
    import exp_002
    path = os.path.join(RUNS, name + ".yaml")
    os.makedirs(RUNS, exist_ok=True)
    with open(path, "w") as f:
        f.write(exp_002.scenario_text(50, 1, "diamond", True, tick_ms=1, radio_ms=1, duration_s=duration_s))
    return path


def logger_on(url, log):
    """lcm-logger recording url into log, as the launcher starts it (its queue limit lifted)."""
    import run as launcher
    env = dict(os.environ, LD_PRELOAD=launcher.LOGGER_SHIM)
    p = subprocess.Popen(["lcm-logger", "-q", "-f", "--lcm-url=" + url, log], env=env, stdout=subprocess.DEVNULL,
                         stderr=subprocess.STDOUT)
    t0 = time.monotonic()
    while not os.path.exists(log) and time.monotonic() - t0 < 5:
        time.sleep(0.02)
    return p


def test_log_complete_50():
    """The 50-robot paper 002 case, 1 s over LCM: the batch run's truth hash; its log holds every transmission
    the robots sent (each once on RADIO_Rnn, and once more in the SIM_TICK that delivers it, the same bytes) and
    every delivery the arena counted; make export writes every message and delivery; make replay publishes every
    event, byte for byte (re-recorded by lcm-logger)."""
    import busauth
    import lcmlog
    from run import reserve_private_bus
    path = paper002_n50("paper002_n50_log", 1.0)
    rc, out, err, run_dir, s = run(path, timeout=600)
    check(rc == 0 and s is not None and s["result"] == "ok" and s["ticks"] == 1000,
          "50 robots, 1 ms tick, 1 s over LCM: exit %d, %s ticks %s" % (rc, s and s["ticks"], err.strip()[-300:]))
    if not s:
        return
    rc_b, _, err_b, _, s_b = run(path, "--in-process", "--no-log", timeout=600)
    check(s_b is not None and s_b["truth_hash"] == s["truth_hash"],
          "the same truth hash in one process: %s, over LCM %s %s" % (s_b and s_b["truth_hash"], s["truth_hash"],
                                                                     err_b.strip()[-200:]))
    log = os.path.join(run_dir, "bus.lcmlog")
    counts = lcmlog.channel_counts(log)
    ticks, radio = s["ticks"], s["radio"]
    sent = {ch: n for ch, n in counts.items() if ch.startswith("RADIO_R")}
    check(len(sent) == 50 and set(sent.values()) == {ticks - 1} and sum(sent.values()) == radio["transmissions"],
          "every robot's broadcasts in the log, once a tick from tick 1: %d channels, %s each (%d), %d in all, the "
          "arena heard %d" % (len(sent), sorted(set(sent.values())), ticks - 1, sum(sent.values()),
                               radio["transmissions"]))
    status = {ch: n for ch, n in counts.items() if ch.startswith("STATUS_R")}
    check(len(status) == 50 and set(status.values()) == {ticks // 100},
          "every robot's statuses (one each 100 ms): %d channels, %s each (%d)"
          % (len(status), sorted(set(status.values())), ticks // 100))
    check(s["log_ticks_recorded"] == ticks + 3 and counts.get("SIM_ACK_R01-R50") == ticks,
          "every tick and every ack of the robot process: SIM_TICK %d (%d + 3), SIM_ACK_R01-R50 %s (%d)"
          % (s["log_ticks_recorded"], ticks, counts.get("SIM_ACK_R01-R50"), ticks))
    # every delivery: the bytes of the broadcast it carries, and per link what the arena counted
    bodies = {}
    for _, _, ch, data in lcmlog.events(log):
        if ch.startswith("RADIO_R"):
            m = lcmlog.decode(data)
            bodies[(m.from_id, m.seq, m.utime)] = busauth.payload_of(data)
    links, rx_rows, same, delivered_tx = {}, 0, 0, set()
    for m in lcmlog.messages(log, {"SIM_TICK"}):
        for d in m.msg.radio:
            rx_rows += 1
            key = (d.msg.from_id, d.msg.seq, d.msg.utime)
            same += bodies.get(key) == d.msg.encode()
            delivered_tx.add(key)
            for to in lcmlog.receivers(m.msg, d):
                links[(d.msg.from_id, to)] = links.get((d.msg.from_id, to), 0) + 1
    want = {(l["from"], l["to"]): l["delivered"] for l in radio["links"] if l["delivered"]}
    check(links == want and len(links) == 50 * 49,
          "deliveries per link in SIM_TICK = the arena's count: %d links, %d deliveries (the arena: %d links, %d)"
          % (len(links), sum(links.values()), len(want), sum(want.values())))
    check(same == rx_rows and len(delivered_tx) == radio["transmissions"] - radio["in_flight"],
          "each delivered broadcast is the bytes sent on RADIO_Rnn: %d of %d; %d transmissions delivered, %d heard "
          "- %d in flight at the end" % (same, rx_rows, len(delivered_tx), radio["transmissions"], radio["in_flight"]))
    # make export: every message a row (SIM_TICK and the robots' ack one per robot), every delivery a row
    p = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "log", "export.py"), log], capture_output=True,
                       text=True, timeout=600)
    check(p.returncode == 0, "export exits 0 (%d) %s" % (p.returncode, p.stderr.strip()[-200:]))
    csv_dir = os.path.join(run_dir, "csv")
    wrong = []
    for ch, n in sorted(counts.items()):
        if ch == "LCM_SELF_TEST":
            continue
        per = 50 if ch in ("SIM_TICK", "SIM_ACK_R01-R50") else 1
        with open(os.path.join(csv_dir, ch + ".csv")) as f:
            rows = sum(1 for _ in f) - 1
        if rows != n * per:
            wrong.append("%s %d rows for %d x %d" % (ch, rows, n, per))
    check(not wrong, "every channel's CSV has a row per message (per robot for SIM_TICK and the ack): %d files%s"
          % (len(counts) - 1, ", wrong: %s" % wrong[:5] if wrong else ""))
    import csv as csvmod
    with open(os.path.join(csv_dir, "SIM_TICK.radio.csv"), newline="") as f:
        rows = list(csvmod.DictReader(f))
    got = sum(int(r["n_to"]) for r in rows)
    first = rows[0] if rows else {}
    check(len(rows) == rx_rows and got == sum(want.values()) and first.get("to_robot_id.0") is not None,
          "SIM_TICK.radio.csv: %d rows (%d deliveries in the log), receivers n_to summing to %d (the arena: %d), "
          "as ids (to_robot_id.0 = %s)" % (len(rows), rx_rows, got, sum(want.values()), first.get("to_robot_id.0")))
    # make replay at full speed onto a bus of its own, recorded again: the same events, byte for byte
    url, hold = reserve_private_bus()
    url += "&recv_buf_size=8388608"
    again = os.path.join(run_dir, "replayed.lcmlog")
    logger = logger_on(url, again)
    try:
        p = subprocess.run([VENV_PY, os.path.join(ROOT, "tools", "log", "replay.py"), log, "--speed", "1",
                            "--lcm-url", url, "--quiet"], capture_output=True, text=True, timeout=300)
        time.sleep(1.0)
    finally:
        logger.send_signal(signal.SIGINT)
        logger.wait(10)
        hold.close()
    check(p.returncode == 0, "replay exits 0 (%d) %s" % (p.returncode, p.stderr.strip()[-200:]))
    a = [(ch, data) for _, _, ch, data in lcmlog.events(log) if ch != "LCM_SELF_TEST"]
    b = [(ch, data) for _, _, ch, data in lcmlog.events(again) if ch != "LCM_SELF_TEST"]
    check(a == b, "the replay re-recorded: %d of %d events, the same channels and bytes in the same order (first "
          "difference at %s)" % (len(b), len(a), next((i for i, (x, y) in enumerate(zip(a, b)) if x != y),
                                                      "none" if a == b else min(len(a), len(b)))))
    mb = os.path.getsize(log) / 1e6 / s["sim_time_s"]
    print("    %.2fx real time over LCM, log %.2f MB per simulated s" % (s["realtime_factor"], mb))


def test_old_log_read():
    """A log of SIM_TICK's shape before the receiver bitmask (lcmtypes/legacy/, its fingerprint then) is read by
    lcmlog, make export (the same radio columns) and the viewer's replay, as a new one is."""
    import struct
    import lcmlog
    sys.path.insert(0, os.path.join(ROOT, "build", "lcmtypes", "python"))
    from ftb import radio_msg_t, sim_radio_rx_v1_t, sim_robot_sensors_t, sim_tick_v1_t, truth_pose_t
    folder = os.path.join(RUNS, "old_log")
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, "bus.lcmlog")
    if os.path.exists(path):
        os.unlink(path)
    w = open(path, "wb")
    for k in range(3):
        t = sim_tick_v1_t()
        t.utime, t.run_id, t.tick, t.period_us = 10000 * k, 7, k, 10000
        t.robots, t.truth = [], []
        for rid in (3, 1, 2):   # not in id order, as a scenario may list them
            r = sim_robot_sensors_t()
            r.robot_id, r.range_mm = rid, []
            r.encoder.utime = t.utime
            p = truth_pose_t()
            p.robot_id, p.x_mm, p.y_mm = rid, 100.0 * rid + k, 50.0
            t.robots.append(r)
            t.truth.append(p)
        t.n_robots = 3
        d = sim_radio_rx_v1_t()
        d.msg = radio_msg_t()
        d.msg.from_id, d.msg.seq, d.msg.kind, d.msg.utime = 2, k, 1, t.utime
        d.to_robot_id = [1, 3]
        d.n_to = 2
        t.radio, t.n_radio, t.objects, t.n_objects = [d], 1, [], 0
        data = t.encode()
        w.write(struct.pack(">IqqII", lcmlog.SYNC, k, t.utime, 8, len(data)) + b"SIM_TICK" + data)
    w.close()
    old_fp = sim_tick_v1_t._get_packed_fingerprint()
    check(old_fp.hex() == "3e549c64123544f4", "the legacy type has the fingerprint of SIM_TICK before the bitmask "
          "(3e549c64123544f4, read off a log of then): %s" % old_fp.hex())
    msgs = [m.msg for m in lcmlog.messages(path)]
    check(len(msgs) == 3 and all(lcmlog.type_name(m) == "sim_tick_v1_t" for m in msgs) and
          [lcmlog.receivers(m, m.radio[0]) for m in msgs] == [[1, 3]] * 3,
          "lcmlog decodes the old shape (fingerprint %s): %s, receivers %s"
          % (old_fp.hex(), [lcmlog.type_name(m) for m in msgs if m], [lcmlog.receivers(m, m.radio[0]) for m in msgs]))
    p = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "log", "export.py"), path], capture_output=True,
                       text=True, timeout=120)
    import csv as csvmod
    rx = os.path.join(folder, "csv", "SIM_TICK.radio.csv")
    rows = list(csvmod.DictReader(open(rx, newline=""))) if os.path.exists(rx) else []
    check(p.returncode == 0 and len(rows) == 3 and all(r["n_to"] == "2" and r["to_robot_id.0"] == "1" and
                                                       r["to_robot_id.1"] == "3" for r in rows),
          "export of the old log: exit %d, SIM_TICK.radio.csv %d rows, n_to and to_robot_id.N as before (%s)"
          % (p.returncode, len(rows), dict(list(rows[0].items())[-3:]) if rows else p.stderr.strip()[-200:]))
    code = ("import sys, json; sys.path.insert(0, %r); import viewer\n"
            "rep = viewer.Replay(viewer.load_types(%r), sys.argv[1])\n"
            "print(json.dumps([len(rep.ticks), rep.bad, rep.ticks[1]['radio']]))\n"
            % (os.path.join(ROOT, "tools", "viewer"), os.path.join(ROOT, "build")))
    p = subprocess.run([VENV_PY, "-c", code, path], capture_output=True, text=True, timeout=60)
    got = json.loads(p.stdout) if p.returncode == 0 and p.stdout.strip() else None
    check(got == [3, 0, [{"from": 2, "to": [1, 3]}]],
          "the viewer's replay reads it: [ticks, undecodable, radio of tick 1] %s (3, 0, from 2 to 1 and 3) %s"
          % (got, p.stderr.strip()[-200:]))


TESTS = [test_200_robots, test_scale_layouts_agree, test_substep_square, test_two_hosts,
         test_every_subscription_filtered, test_log_complete_50, test_old_log_read]

if __name__ == "__main__":
    print("usage: it_scale is a module of tests/integration/run_all.py: "
          "run_all.py 200_robots scale_layouts_agree substep_square two_hosts every_subscription_filtered "
          "log_complete_50 old_log_read")

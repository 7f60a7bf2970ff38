#!/usr/bin/env python3
"""Integration tests: whole scenarios through the real launcher, real LCM
(udpm, ttl=0), real ODE, real lcm-logger, at SPEED=max in lockstep.

Each check prints what it measured beside its limit. Exit 0 if all pass.
    tests/integration/run_all.py [NAME ...]     (run only the named tests)
"""
import csv
import glob
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from itest import ROOT, HERE, RUNS, RUN, failures, check, run, duration_goal, scn  # noqa: E402,F401
import lcmlog  # noqa: E402  (tools/ is on the path through itest)


def test_square():
    """Default scenario: three 1 m squares end on the commanded pose; odometry agrees with truth."""
    rc, out, err, run_dir, s = run(os.path.join(ROOT, "scenarios", "default.yaml"))
    check(rc == 0, "default scenario exits 0 (got %d) %s" % (rc, err.strip()[-300:]))
    if not s:
        return check(False, "summary.json written")
    check(s["end_reason"] == "all tasks done", "ends because all tasks are done (%s)" % s["end_reason"])
    for r in s["robots"]:
        check(r["tasks_done"] == 8, "R%02d did 8/8 tasks (%d)" % (r["id"], r["tasks_done"]))
        check(r["end_error_mm"] <= 20, "R%02d true end within 20 mm of commanded: %.1f mm" % (r["id"], r["end_error_mm"]))
        check(r["end_error_deg"] <= 2, "R%02d true end within 2 deg: %.2f deg" % (r["id"], r["end_error_deg"]))
        check(r["odom_error_mm"] is not None and r["odom_error_mm"] <= 20,
              "R%02d odometry within 20 mm of truth: %s mm" % (r["id"], r["odom_error_mm"]))
        check(r["odom_error_deg"] is not None and r["odom_error_deg"] <= 2,
              "R%02d odometry within 2 deg of truth: %s deg" % (r["id"], r["odom_error_deg"]))
    for key in ("sim_time_s", "wall_time_s", "realtime_factor", "seed", "truth_hash", "robots"):
        check(key in s, "summary.json has %s" % key)
    for f in ("bus.lcmlog", "scenario.yaml", "summary.json"):
        check(os.path.exists(os.path.join(run_dir, f)), "run folder holds %s" % f)
    check(out.strip().splitlines()[-1].startswith("run folder: "), "last line names the run folder")
    print("    realtime factor %.0fx, %.1f us per tick" % (s["realtime_factor"], s["time_per_tick_us"]["total"]))
    test_square.run_dir, test_square.summary = run_dir, s


def test_log_readable():
    """The run's log reads with lcm-logplayer and with the PyPI lcm binding."""
    run_dir = getattr(test_square, "run_dir", None)
    if not run_dir:
        return check(False, "needs the square run")
    log = os.path.join(run_dir, "bus.lcmlog")
    p = subprocess.run(["lcm-logplayer", "-s", "1000", "-l", "udpm://239.255.99.99:7999?ttl=0", log],
                       capture_output=True, text=True, timeout=120)
    check(p.returncode == 0, "lcm-logplayer plays the log (exit %d) %s" % (p.returncode, p.stderr.strip()[-200:]))
    venv_py = os.path.join(ROOT, "build", "venv", "bin", "python")
    p = subprocess.run([venv_py, os.path.join(ROOT, "tools", "log", "log_truth.py"), log],
                       capture_output=True, text=True, timeout=120)
    check(p.returncode == 0, "PyPI lcm EventLog reads the log (exit %d) %s" % (p.returncode, p.stderr.strip()[-300:]))
    if p.returncode:
        return
    got = json.loads(p.stdout)
    s = test_square.summary
    check(got["SIM_TICK"] >= s["ticks"], "log has every SIM_TICK: %d >= %d ticks" % (got["SIM_TICK"], s["ticks"]))
    # A log cut off mid-event (a killed run): read up to the last whole event.
    cut = os.path.join(RUNS, "truncated.lcmlog")
    with open(log, "rb") as f, open(cut, "wb") as g:
        g.write(f.read()[: os.path.getsize(log) // 2 + 37])
    p2 = subprocess.run([venv_py, os.path.join(ROOT, "tools", "log", "log_truth.py"), cut], capture_output=True,
                        text=True, timeout=120)
    part = json.loads(p2.stdout) if p2.returncode == 0 else {}
    check(p2.returncode == 0 and 0 < part.get("SIM_TICK", 0) < got["SIM_TICK"],
          "a truncated log reads up to its last whole event: %s of %d ticks" % (part.get("SIM_TICK"), got["SIM_TICK"]))
    for r in s["robots"]:
        last = got["last_truth"][str(r["id"])]
        d = ((last[0] - r["true_end"][0]) ** 2 + (last[1] - r["true_end"][1]) ** 2) ** 0.5
        check(d < 0.01, "R%02d last truth in the log equals the summary's true end (%.4f mm apart)" % (r["id"], d))


def test_spy_decodes():
    """lcm-spy's own type database (lcm.spy.LCMTypeDatabase) finds and decodes every message of the log."""
    run_dir = getattr(test_square, "run_dir", None)
    if not run_dir:
        return check(False, "needs the square run")
    b = os.path.join(ROOT, "build")
    cp = ":".join([os.path.join(b, "ftb_types.jar"), "/usr/share/java/lcm.jar",
                   "/usr/share/java/jchart2d.jar", os.path.join(b, "java-tools")])
    p = subprocess.run(["java", "-cp", cp, "SpyCheck", os.path.join(run_dir, "bus.lcmlog")],
                       capture_output=True, text=True, timeout=120)
    rows = [l.split() for l in p.stdout.splitlines() if len(l.split()) == 3]
    ours = {ch: (int(n), t) for ch, n, t in rows if ch != "LCM_SELF_TEST"}   # LCM's own probe
    robot_acks = [ch for ch in ours if ch.startswith("SIM_ACK_R")]   # SIM_ACK_R01-R03: one robot process
    for ch in ["SIM_TICK", "SIM_ACK_CC", "STATUS_R01", "TASK_R01"] + robot_acks[:1]:
        check(ch in ours and ours[ch][1].startswith("ftb."), "spy decodes %s as %s" % (ch, ours.get(ch)))
    check(all(t != "UNKNOWN" for n, t in ours.values()), "no channel of ours has an unknown type")


def test_straight_and_turn():
    """A straight 1 m ends within 5 mm of 1 m; a 90 degree turn within 1 degree."""
    rc, out, err, run_dir, s = run(scn("straight"))
    check(rc == 0 and s is not None, "straight run exits 0 (%d) %s" % (rc, err.strip()[-200:]))
    if s:
        r = s["robots"][0]
        travelled = ((r["true_end"][0] - 300) ** 2 + (r["true_end"][1] - 500) ** 2) ** 0.5
        check(abs(travelled - 1000) <= 5, "straight travelled 1000 mm +- 5: %.2f mm" % travelled)
        check(abs(r["true_end"][1] - 500) <= 5, "straight stays on its line: lateral %.2f mm" % (r["true_end"][1] - 500))
    rc, out, err, run_dir, s = run(scn("turn"))
    check(rc == 0 and s is not None, "turn run exits 0 (%d) %s" % (rc, err.strip()[-200:]))
    if s:
        r = s["robots"][0]
        check(abs(r["true_end"][2] - 90) <= 1, "turn ends at 90 +- 1 deg: %.3f deg" % r["true_end"][2])
        moved = ((r["true_end"][0] - 500) ** 2 + (r["true_end"][1] - 500) ** 2) ** 0.5
        check(moved <= 5, "turn stays in place: centre moved %.2f mm" % moved)


def test_determinism():
    """Same scenario and seed twice: the same ground-truth trace hash."""
    hashes = []
    for _ in range(2):
        rc, out, err, run_dir, s = run(scn("short"))
        check(rc == 0 and s is not None, "short run exits 0 (%d)" % rc)
        hashes.append(s["truth_hash"] if s else None)
    check(hashes[0] is not None and hashes[0] == hashes[1], "same truth hash twice: %s %s" % tuple(hashes))
    first = getattr(test_square, "summary", None)
    if first:
        rc, out, err, run_dir, s = run(os.path.join(ROOT, "scenarios", "default.yaml"))
        check(s is not None and s["truth_hash"] == first["truth_hash"],
              "default scenario again: same hash %s == %s" % (first["truth_hash"], s and s["truth_hash"]))


def test_process_layouts_agree():
    """A process per robot or all robots in one process: the same run, bit for bit."""
    hashes = {}
    for per in ("0", "1"):
        rc, out, err, run_dir, s = run(os.path.join(ROOT, "scenarios", "default.yaml"), "--robots-per-process", per)
        hashes[per] = s and s["truth_hash"]
        if s:
            print("    robots per process %s: %.0fx real time" % (per if per != "0" else "all", s["realtime_factor"]))
    check(hashes["0"] is not None and hashes["0"] == hashes["1"],
          "same truth hash in both layouts: %s %s" % (hashes["0"], hashes["1"]))


def read_log(run_dir):
    """(truth {robot id: {utime: (x, y, th)}}, reads [(robot id, tag, read utime, tick utime)]) of a run."""
    venv_py = os.path.join(ROOT, "build", "venv", "bin", "python")
    code = ("import sys, json; sys.path.insert(0, %r); import lcm; from ftb import sim_tick_t\n"
            "tr = {}; reads = []\n"
            "for ev in lcm.EventLog(sys.argv[1], 'r'):\n"
            "    if ev.channel != 'SIM_TICK': continue\n"
            "    m = sim_tick_t.decode(ev.data)\n"
            "    for t in m.truth: tr.setdefault(t.robot_id, {})[m.utime] = (t.x_mm, t.y_mm, t.theta_rad)\n"
            "    for r in m.robots:\n"
            "        if r.rfid_tag_id: reads.append((r.robot_id, r.rfid_tag_id, r.rfid_read_utime, m.utime))\n"
            "print(json.dumps({'truth': {k: sorted(v.items()) for k, v in tr.items()}, 'reads': reads}))\n"
            % os.path.join(ROOT, "build", "lcmtypes", "python"))
    p = subprocess.run([venv_py, "-c", code, os.path.join(run_dir, "bus.lcmlog")], capture_output=True,
                       text=True, timeout=120)
    if p.returncode:
        raise RuntimeError(p.stderr)
    got = json.loads(p.stdout)
    truth = {int(k): {u: tuple(x) for u, x in v} for k, v in got["truth"].items()}
    return truth, [tuple(r) for r in got["reads"]]


def test_rfid_geometry():
    """An RFID read fires where and when the reader enters the tag's radius."""
    rc, out, err, run_dir, s = run(scn("rfid_line"))
    check(rc == 0 and s is not None, "rfid_line run exits 0 (%d)" % rc)
    if not s:
        return
    truth, reads = read_log(run_dir)
    tags = {1: (800, 500), 2: (1100, 520)}
    radius, offset = 30.0, 40.0
    check(sorted(r[1] for r in reads) == [1, 2], "tags 1 and 2 read once each, tag 3 never: %s"
          % [r[1] for r in reads])
    tr = truth[1]
    times = sorted(tr)
    for rid, tag, read_us, tick_us in reads:
        if tag not in tags:
            continue
        # truth is at tick starts: interpolate the reader point at the read time
        t0 = max(u for u in times if u <= read_us)
        t1 = min(u for u in times if u >= read_us)
        f = 0 if t1 == t0 else (read_us - t0) / (t1 - t0)
        x = tr[t0][0] + f * (tr[t1][0] - tr[t0][0]) + offset * math.cos(tr[t0][2])
        y = tr[t0][1] + f * (tr[t1][1] - tr[t0][1]) + offset * math.sin(tr[t0][2])
        d = math.hypot(x - tags[tag][0], y - tags[tag][1])
        check(abs(d - radius) <= 0.5, "tag %d read at t=%.4f s with the reader %.2f mm from its centre "
              "(radius %.0f +- 0.5)" % (tag, read_us * 1e-6, d, radius))
        check(x < tags[tag][0], "tag %d read on entry, before the centre (reader x %.1f < %d)"
              % (tag, x, tags[tag][0]))
        check(t0 < read_us <= tick_us, "tag %d read reported in the tick after it happened" % tag)


def test_noise_determinism():
    """All noise on: the same seed gives the same trace, another seed another one."""
    hashes = []
    for args in ((), (), ("--seed", "12")):
        rc, out, err, run_dir, s = run(scn("noisy"), *args)
        hashes.append(s and s["truth_hash"])
        if s and not args:
            r = s["robots"]
            check(sum(x["rfid_reads"] for x in r) > 0 and sum(x["rfid_misses"] for x in r) > 0,
                  "reads and misses happen: %s" % [(x["rfid_reads"], x["rfid_misses"], x["rfid_false_reads"])
                                                   for x in r])
    check(hashes[0] is not None and hashes[0] == hashes[1], "same seed, same hash: %s %s" % tuple(hashes[:2]))
    check(hashes[2] is not None and hashes[2] != hashes[0], "seed 12 gives another trace: %s" % hashes[2])


def test_bad_scenarios():
    """Each malformed scenario: file:line: field: message, exit 2, no process started."""
    before = set(glob.glob(os.path.join(RUNS, "*")))
    for path in sorted(glob.glob(os.path.join(HERE, "bad", "*.yaml"))):
        with open(path) as f:
            expect = re.match(r"# expect: (.*)", f.readline()).group(1)
        p = subprocess.run(RUN + [path, "--speed", "max", "--private-bus", "--runs-dir", RUNS], capture_output=True, text=True,
                           timeout=30)
        msg = p.stderr.strip()
        check(p.returncode == 2 and msg.startswith(path + expect),
              "%s: exit %d, '%s'" % (os.path.basename(path), p.returncode, msg))
    check(set(glob.glob(os.path.join(RUNS, "*"))) == before, "no run folder made for a bad scenario")


def test_robot_dies():
    """A robot that dies mid-run stops the run with its name and status; the log stays readable."""
    rc, out, err, run_dir, s = run(scn("short"), "--robots-per-process", "1",
                                   env={"FTB_FAULT_EXIT_R02": "1.5"})
    check(rc == 1, "run exits 1 when R02 dies (got %d)" % rc)
    line = [l for l in err.splitlines() if "run failed" in l]
    check(re.search(r"run failed: R02 \(pid \d+\) exited with status 42", err) is not None,
          "error names R02 and its status 42: %s" % line)
    check(s is not None and s["result"] == "failed" and "R02" in s["end_reason"],
          "summary.json records the failure: %s" % (s and s["end_reason"]))
    if run_dir:
        venv_py = os.path.join(ROOT, "build", "venv", "bin", "python")
        p = subprocess.run([venv_py, os.path.join(ROOT, "tools", "log", "log_truth.py"), os.path.join(run_dir, "bus.lcmlog")],
                           capture_output=True, text=True, timeout=60)
        got = json.loads(p.stdout) if p.returncode == 0 else {}
        check(p.returncode == 0 and got.get("SIM_TICK", 0) >= 100,
              "log so far readable: %s SIM_TICK events (>= 100 for 1.5 s)" % got.get("SIM_TICK"))
    # The same with both robots in one process: the process is named.
    rc, out, err, run_dir, s = run(scn("short"), env={"FTB_FAULT_EXIT_R02": "1.5"})
    line = [l for l in err.splitlines() if "run failed" in l or "fault injection" in l]
    check(rc == 1 and re.search(r"run failed: R01-R02 \(pid \d+\) exited with status 42", err) is not None
          and "R02: fault injection" in err, "grouped: names the process R01-R02 and robot R02: %s" % line)


def test_garbage_messages():
    """Wrong-type packets on our channels are counted and ignored; the run still succeeds."""
    url = "udpm://239.255.97.%d:%d?ttl=0" % (os.getpid() % 250 + 1, 30000 + os.getpid() % 20000)
    venv_py = os.path.join(ROOT, "build", "venv", "bin", "python")
    stop = threading.Event()

    def spam():
        code = ("import lcm,time,sys\nl=lcm.LCM(sys.argv[1])\n"
                "for i in range(400):\n"
                "  for ch in ('SIM_TICK','SIM_ACK_R01','STATUS_R01','TASK_R01','STATUS_R02','SIM_ACK_CC'):\n"
                "    l.publish(ch, bytes([i % 256]) * (i % 40))\n"
                "  time.sleep(0.005)\n")
        while not stop.is_set():
            subprocess.run([venv_py, "-c", code, url], timeout=60)
            break
    t = threading.Thread(target=spam)
    p = subprocess.Popen(RUN + [scn("short"), "--speed", "2", "--quiet", "--runs-dir", RUNS, "--lcm-url", url],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(0.5)
    t.start()
    out, err = p.communicate(timeout=120)
    stop.set()
    t.join()
    check(p.returncode == 0, "run with garbage on the bus exits 0 (got %d) %s" % (p.returncode, err.strip()[-300:]))
    check("ignored: unsigned: " in err, "garbage is reported (as unsigned: it carries no trailer): %s"
          % (err.strip().splitlines()[:1]))
    robot_lines = [l for l in err.splitlines() if re.match(r"R01-R02: TASK_R01: ignored", l)]
    check(1 <= len(robot_lines) <= 12, "the robots report TASK_R01's garbage per channel, at most a line a "
          "second: %d lines (%s)" % (len(robot_lines), robot_lines[-1:] if robot_lines else ""))
    m = re.search(r"^run folder: (.*)$", out, re.M)
    if m:
        with open(os.path.join(m.group(1), "summary.json")) as f:
            s = json.load(f)
        check(s["bad_messages"] > 0, "arena counted %d bad messages" % s["bad_messages"])
        check(os.path.exists(os.path.join(m.group(1), "path.png")) and "skipped" in err,
              "plots made from a log with garbage in it, skipping what does not decode")
        check(all(r["tasks_done"] == r["tasks_total"] for r in s["robots"]), "robots still finished their tasks")


# Reads a run's log and prints JSON: per RADIO_Rnn message its channel,
# from_id, seq, kind, utime, x_mm, and whether the robot process's ack for
# that tick came after it in the log; the true x of each robot per utime.
RADIO_LOG_READER = r"""
import json, sys
sys.path.insert(0, sys.argv[2])
import lcm
from ftb import radio_msg_t, robot_status_t, sim_ack_t, sim_tick_t
msgs, first_ack, truth, last_status = [], {}, {}, {}
for i, ev in enumerate(lcm.EventLog(sys.argv[1], 'r')):
    if ev.channel.startswith('RADIO_R'):
        m = radio_msg_t.decode(ev.data)
        msgs.append({'ch': ev.channel, 'from': m.from_id, 'seq': m.seq, 'kind': m.kind, 'utime': m.utime,
                     'x': m.x_mm, 'slot': m.slot, 'at': i})
    elif ev.channel.startswith('SIM_ACK_R'):
        first_ack.setdefault(sim_ack_t.decode(ev.data).utime, i)
    elif ev.channel == 'SIM_TICK':
        t = sim_tick_t.decode(ev.data)
        for p in t.truth:
            truth.setdefault(p.robot_id, {})[t.utime] = p.x_mm
    elif ev.channel.startswith('STATUS_R'):
        st = robot_status_t.decode(ev.data)
        last_status[st.robot_id] = {'rejected': st.rejected, 'last_error': st.last_error}
for m in msgs:   # the robot process's ack of the broadcast's tick comes after it
    m['before_ack'] = m['at'] < first_ack.get(m['utime'], -1)
print(json.dumps({'msgs': msgs, 'truth': {k: sorted(v.items()) for k, v in truth.items()},
                  'last_status': last_status}))
"""


def test_radio_broadcast():
    """With a radio section each robot broadcasts KIND_STATE every period_ms on RADIO_Rnn, before its ack."""
    rc, out, err, run_dir, s = run(scn("radio_broadcast"))
    check(rc == 0 and s is not None, "radio run exits 0 (%d) %s" % (rc, err.strip()[-200:]))
    if not s:
        return
    venv_py = os.path.join(ROOT, "build", "venv", "bin", "python")
    p = subprocess.run([venv_py, "-c", RADIO_LOG_READER, os.path.join(run_dir, "bus.lcmlog"),
                        os.path.join(ROOT, "build", "lcmtypes", "python")], capture_output=True, text=True, timeout=120)
    check(p.returncode == 0, "the log reads (%s)" % p.stderr.strip()[-200:])
    if p.returncode:
        return
    got = json.loads(p.stdout)
    truth = {int(k): dict(v) for k, v in got["truth"].items()}
    sim_us = s["sim_time_s"] * 1e6
    for rid in (1, 2):
        ms = [m for m in got["msgs"] if m["ch"] == "RADIO_R%02d" % rid]
        # the first at 10 ms (tick 1) + half a period, then every 200 ms to the end
        want = int((sim_us - 110000) // 200000) + 1
        check(abs(len(ms) - want) <= 1, "R%02d broadcast %d times in %.2f s (every 200 ms: %d)"
              % (rid, len(ms), s["sim_time_s"], want))
        if not ms:
            continue
        gaps = sorted(set(b["utime"] - a["utime"] for a, b in zip(ms, ms[1:])))
        check(gaps == [200000], "R%02d broadcasts exactly 200 ms apart: %s us" % (rid, gaps))
        check(ms[0]["utime"] == 110000, "R%02d's first broadcast at 110 ms: %d us" % (rid, ms[0]["utime"]))
        check([m["seq"] for m in ms] == list(range(len(ms))), "R%02d seq 0, 1, 2, ... without a gap" % rid)
        check(all(m["from"] == rid and m["kind"] == 1 and m["slot"] == -1 for m in ms),
              "R%02d: from_id %d, KIND_STATE, slot -1 in every one" % (rid, rid))
        errs = [abs(m["x"] - truth[rid][m["utime"]]) for m in ms if m["utime"] in truth[rid]]
        check(errs and max(errs) < 5, "R%02d broadcast x within 5 mm of its true x: worst %.2f mm"
              % (rid, max(errs) if errs else -1))
    # the arena delivered each one to the other robot (500 mm apart, range 1 m, no loss), and the
    # firmware took every delivery: nothing refused in the robots' last statuses
    links = {(l["from"], l["to"]): l for l in s.get("radio", {}).get("links", [])}
    for a, b in ((1, 2), (2, 1)):
        sent = len([m for m in got["msgs"] if m["from"] == a])
        l = links.get((a, b), {})
        check(l.get("lost") == 0 and sent - 1 <= l.get("delivered", -9) <= sent,
              "R%02d -> R%02d: %s of %d delivered, %s lost" % (a, b, l.get("delivered"), sent, l.get("lost")))
    check(all(r.get("rejected", 0) == 0 for r in got["last_status"].values()) and len(got["last_status"]) == 2,
          "the robots refused none of the deliveries (status rejected: %s)" % got["last_status"])
    late = [m for m in got["msgs"] if not m["before_ack"]]
    check(got["msgs"] and not late, "every broadcast is in the log before its tick's ack: %d of %d after"
          % (len(late), len(got["msgs"])))


# Reads a camera run's log (PyPI lcm + the generated types) and prints JSON:
# per CAMERA_POSES message its frame time, publish time, frame_seq and the
# error of each robot marker against SIM_TICK.truth[] at the frame's utime.
CAMERA_LOG_READER = r"""
import json, math, sys
sys.path.insert(0, sys.argv[2])
import lcm
from ftb import sim_tick_t, camera_poses_t
truth, frames, bad = {}, [], 0
for ev in lcm.EventLog(sys.argv[1], "r"):
    if ev.channel == "SIM_TICK":
        m = sim_tick_t.decode(ev.data)
        if m.tick >= 0:
            truth[m.utime] = {t.robot_id: (t.x_mm, t.y_mm, t.theta_rad) for t in m.truth}
    elif ev.channel == "CAMERA_POSES":
        m = camera_poses_t.decode(ev.data)
        errs = {}
        for p in m.poses:
            if p.robot_id and m.utime in truth and p.robot_id in truth[m.utime]:
                x, y, th = truth[m.utime][p.robot_id]
                dth = (p.theta_rad - th + math.pi) % (2 * math.pi) - math.pi
                errs[p.robot_id] = [math.hypot(p.x_mm - x, p.y_mm - y), abs(math.degrees(dth)), p.has_heading]
            bad += p.utime != m.utime
        frames.append({"utime": m.utime, "pub": m.publish_utime, "seq": m.frame_seq,
                       "known": m.utime in truth, "errs": errs})
print(json.dumps({"frames": frames, "pose_utime_mismatch": bad}))
"""


def camera_frames(run_dir):
    venv_py = os.path.join(ROOT, "build", "venv", "bin", "python")
    p = subprocess.run([venv_py, "-c", CAMERA_LOG_READER, os.path.join(run_dir, "bus.lcmlog"),
                        os.path.join(ROOT, "build", "lcmtypes", "python")],
                       capture_output=True, text=True, timeout=300)
    check(p.returncode == 0, "camera log readable (exit %d) %s" % (p.returncode, p.stderr.strip()[-300:]))
    return json.loads(p.stdout) if p.returncode == 0 else None


def camera_frame_times(sim_s, tick_ms=10, fps=30.0):
    """The utimes [us] of the ticks the camera works on (lockstep_takes_part, tick >= 1)."""
    period_ms, out = 1000.0 / fps, []
    for k in range(1, int(round(sim_s * 1000 / tick_ms))):
        if math.floor(k * tick_ms / period_ms + 1e-9) != math.floor((k - 1) * tick_ms / period_ms + 1e-9):
            out.append(k * tick_ms * 1000)
    return out


def test_camera():
    """Camera at SPEED=max: 30 fps of poses within 5 mm of truth; with drops and latency, only frames seen, own time."""
    limit_mm, limit_deg = 5.0, 2.0
    rc, out, err, run_dir, s = run(scn("camera"))
    check(rc == 0 and s is not None and s["result"] == "ok",
          "camera run exits 0 (%d) %s" % (rc, err.strip()[-300:]))
    if not s:
        return
    print("    realtime factor with the camera %.0fx, %.1f us per tick" % (s["realtime_factor"], s["time_per_tick_us"]["total"]))
    got = camera_frames(run_dir)
    if not got:
        return
    frames = got["frames"]
    expect = camera_frame_times(s["sim_time_s"])
    times = [f["utime"] for f in frames]
    # pipelined (sim/camera/main.cpp): a frame goes out at the next camera tick, so the last is not sent
    check(times == expect[:len(times)] and len(expect) - len(times) <= 2,
          "a frame on every camera tick: %d frames, %d camera ticks" % (len(times), len(expect)))
    fps = (len(times) - 1) / ((times[-1] - times[0]) * 1e-6) if len(times) > 1 else 0
    check(abs(fps - 30) < 0.5, "CAMERA_POSES at 30 fps of simulated time: %.2f fps" % fps)
    gaps = sorted(set(b - a for a, b in zip(times, times[1:])))
    check(set(gaps) <= {30000, 40000}, "frame intervals are 30 or 40 ms (10 ms ticks): %s us" % gaps)
    nxt = dict(zip(expect, expect[1:]))
    check(all(f["pub"] == nxt.get(f["utime"]) for f in frames),
          "without latency each frame is published at the next camera tick (rendered after the ack)")
    errs = [e for f in frames for e in f["errs"].values()]
    complete = sum(len(f["errs"]) == 3 for f in frames)
    check(complete == len(frames), "all 3 robots in every frame: %d of %d frames" % (complete, len(frames)))
    worst_mm = max(e[0] for e in errs) if errs else 1e9
    worst_deg = max(e[1] for e in errs if e[2]) if errs else 1e9
    rms_mm = math.sqrt(sum(e[0] ** 2 for e in errs) / max(1, len(errs)))
    check(worst_mm <= limit_mm, "tracked positions within %.0f mm of the truth at the frame's utime: "
          "worst %.2f mm, rms %.2f mm over %d" % (limit_mm, worst_mm, rms_mm, len(errs)))
    check(worst_deg <= limit_deg, "tracked headings within %.0f deg: worst %.2f deg" % (limit_deg, worst_deg))
    check(got["pose_utime_mismatch"] == 0, "every pose carries its frame's utime")

    # Faults: 20 % of the frames dropped, 100 ms latency.
    with open(scn("camera")) as f:
        text = f.read()
    fault = os.path.join(RUNS, "camera_faults.yaml")
    with open(fault, "w") as f:
        f.write(text.replace("name: camera", "name: camera_faults")
                + "  drop_probability: 0.2\n  latency_ms: 100\n")
    rc, out, err, run_dir, s = run(fault)
    check(rc == 0 and s is not None and s["result"] == "ok",
          "camera fault run exits 0 (%d) %s" % (rc, err.strip()[-300:]))
    got = s and camera_frames(run_dir)
    if not got:
        return
    frames = got["frames"]
    camera_ticks = camera_frame_times(s["sim_time_s"])
    seqs = [f["seq"] for f in frames]
    dropped = len(camera_ticks) - len(frames)
    check(seqs == sorted(set(seqs)) and 0.1 < dropped / len(camera_ticks) < 0.35,
          "frames published once each, in order, some dropped: %d of %d frames missing"
          % (dropped, len(camera_ticks)))
    check(all(f["utime"] == camera_ticks[f["seq"]] for f in frames if f["seq"] < len(camera_ticks)),
          "each frame stamped with its own frame time (frame_seq -> camera tick)")
    lat = [f["pub"] - f["utime"] for f in frames]
    check(lat and min(lat) >= 100000 and max(lat) < 140000,
          "published 100 ms after the frame, at the next camera tick: %d..%d us" % (min(lat), max(lat)))
    errs = [e for f in frames for e in f["errs"].values()]
    worst_mm = max(e[0] for e in errs) if errs else 1e9
    check(worst_mm <= limit_mm, "delayed poses match the truth at the frame's own utime: worst %.2f mm" % worst_mm)


# Reads a camera master run's log: every POSE_FIX_Rnn message and each
# robot's last status pose_fixes count, as JSON.
MASTER_LOG_READER = r"""
import json, sys
sys.path.insert(0, sys.argv[2])
import lcm
from ftb import pose_fix_t, robot_status_t
fixes, last = [], {}
for ev in lcm.EventLog(sys.argv[1], "r"):
    if ev.channel.startswith("POSE_FIX_R"):
        m = pose_fix_t.decode(ev.data)
        fixes.append([ev.channel, m.utime, m.ref_utime, m.x_mm, m.y_mm, m.theta_rad, m.has_heading])
    elif ev.channel.startswith("STATUS_R"):
        m = robot_status_t.decode(ev.data)
        last[m.robot_id] = m.pose_fixes
print(json.dumps({"fixes": fixes, "pose_fixes": last}))
"""


def test_camera_master():
    """Camera master mode: the command center's fixes from CAMERA_POSES hold odometry to the camera's accuracy; without them it drifts."""
    bound_mm, bound_deg, drift_mm = 5.0, 1.5, 30.0
    runs = []
    for _ in range(2):
        rc, out, err, run_dir, s = run(scn("camera_master"))
        check(rc == 0 and s is not None and s["result"] == "ok",
              "camera master run exits 0 (%d) %s" % (rc, err.strip()[-300:]))
        if not s:
            return
        venv_py = os.path.join(ROOT, "build", "venv", "bin", "python")
        p = subprocess.run([venv_py, "-c", MASTER_LOG_READER, os.path.join(run_dir, "bus.lcmlog"),
                            os.path.join(ROOT, "build", "lcmtypes", "python")],
                           capture_output=True, text=True, timeout=300)
        check(p.returncode == 0, "camera master log readable (exit %d) %s" % (p.returncode, p.stderr.strip()[-300:]))
        if p.returncode:
            return
        runs.append((s, json.loads(p.stdout)))
    s, got = runs[0]
    print("    realtime factor %.0fx; %d fixes sent" % (s["realtime_factor"], len(got["fixes"])))
    for r in s["robots"]:
        n = got["pose_fixes"].get(str(r["id"]), 0)
        check(n > 0, "R%02d applied position fixes: status pose_fixes %d" % (r["id"], n))
        check(r["odom_error_mm"] is not None and r["odom_error_mm"] <= bound_mm,
              "R%02d odometry with fixes within %.0f mm of the truth: %.2f mm" % (r["id"], bound_mm, r["odom_error_mm"]))
        check(r["odom_error_deg"] is not None and r["odom_error_deg"] <= bound_deg,
              "R%02d odometry heading with fixes within %.1f deg: %.2f deg" % (r["id"], bound_deg, r["odom_error_deg"]))
    sent = {}
    for f in got["fixes"]:
        sent[f[0]] = sent.get(f[0], 0) + 1
    for r in s["robots"]:
        ch = "POSE_FIX_R%02d" % r["id"]
        refs = [f[2] for f in got["fixes"] if f[0] == ch]
        check(len(refs) == len(set(refs)), "%s: at most one fix per status (%d fixes, %d statuses)"
              % (ch, len(refs), len(set(refs))))
        check(got["pose_fixes"].get(str(r["id"]), 0) <= sent.get(ch, 0),
              "R%02d applied no more fixes than were sent (%d of %d)"
              % (r["id"], got["pose_fixes"].get(str(r["id"]), 0), sent.get(ch, 0)))
    check(runs[0][1]["fixes"] == runs[1][1]["fixes"], "the same fixes, bit for bit, in two runs (%d, %d)"
          % (len(runs[0][1]["fixes"]), len(runs[1][1]["fixes"])))
    # The same run without master mode: odometry alone.
    with open(scn("camera_master")) as f:
        text = f.read()
    plain = os.path.join(RUNS, "camera_no_master.yaml")
    with open(plain, "w") as f:
        f.write(text.replace("name: camera_master", "name: camera_no_master").replace("master: true", "master: false"))
    rc, out, err, run_dir, s2 = run(plain)
    check(rc == 0 and s2 is not None, "run without master mode exits 0 (%d) %s" % (rc, err.strip()[-300:]))
    if not s2:
        return
    worst = max(r["odom_error_mm"] for r in s2["robots"])
    check(worst > drift_mm, "without fixes odometry drifts: worst %.1f mm > %.0f mm (%s)" % (
        worst, drift_mm, ", ".join("R%02d %.1f mm %.1f deg" % (r["id"], r["odom_error_mm"], r["odom_error_deg"])
                                   for r in s2["robots"])))


def programs():
    """Every program a user can run: build/bin/*, tools/*.py and *.sh, and this folder's scripts."""
    bins = sorted(glob.glob(os.path.join(ROOT, "build", "bin", "*")))
    scripts = sorted(glob.glob(os.path.join(ROOT, "tools", "*.py")) + glob.glob(os.path.join(ROOT, "tools", "*", "*.py")) +
                     glob.glob(os.path.join(ROOT, "tools", "*.sh")) +
                     glob.glob(os.path.join(HERE, "*.sh")) + glob.glob(os.path.join(HERE, "*.py")))
    return bins, scripts


def test_help():
    """Every program answers --help with its own usage on stdout, exit 0."""
    bins, scripts = programs()
    names = {os.path.basename(b) for b in bins}
    for want in ("robot", "arena", "cc", "scenario-check", "camera", "tracker", "bench-physics", "bench-camera",
                 "bench-planner"):
        check(want in names, "build/bin/%s exists" % want)
    venv_py = os.path.join(ROOT, "build", "venv", "bin", "python")
    for prog in bins + scripts:
        argv = ([venv_py, prog] if prog.endswith(".py") else [prog]) + ["--help"]
        try:
            p = subprocess.run(argv, capture_output=True, text=True, timeout=30, env=dict(os.environ, DISPLAY=""))
        except subprocess.TimeoutExpired:
            check(False, "%s --help returns within 30 s" % os.path.relpath(prog, ROOT))
            continue
        name = os.path.splitext(os.path.basename(prog))[0]
        head = p.stdout.strip().splitlines()[0] if p.stdout.strip() else ""
        check(p.returncode == 0 and name in p.stdout,
              "%s --help: exit %d, usage names %s: '%s'" % (os.path.relpath(prog, ROOT), p.returncode, name, head[:90]))
    p = subprocess.run([os.path.join(ROOT, "build", "bin", "scenario-check"), "--bogus"], capture_output=True, text=True)
    check(p.returncode == 2 and "usage: scenario-check" in p.stderr,
          "scenario-check --bogus: exit %d, usage on stderr" % p.returncode)
    p = subprocess.run([os.path.join(ROOT, "build", "bin", "tracker"), "--bogus"], capture_output=True, text=True)
    check(p.returncode == 2 and "tracker: unknown or incomplete option '--bogus'" in p.stderr and
          "usage: tracker" in p.stderr, "tracker --bogus: exit %d, its own usage: %s" % (p.returncode, p.stderr.strip().splitlines()[0][:80]))


def test_export():
    """make export: one CSV per channel, its header the column names of lcmlog.rows() (units in units.csv), rows =
    messages (per robot for SIM_TICK)."""
    run_dir = getattr(test_square, "run_dir", None)
    if not run_dir:
        return check(False, "needs the square run")
    import lcmlog
    log = os.path.join(run_dir, "bus.lcmlog")
    p = subprocess.run(["make", "--no-print-directory", "-C", ROOT, "export", "LOG=" + log], capture_output=True,
                       text=True, timeout=300)
    check(p.returncode == 0, "make export exits 0 (%d) %s" % (p.returncode, p.stderr.strip()[-200:]))
    counts = lcmlog.channel_counts(log)
    n_robots = len(test_square.summary["robots"])
    csv_dir = os.path.join(run_dir, "csv")
    for ch, n in sorted(counts.items()):
        path = os.path.join(csv_dir, ch + ".csv")
        if ch == "LCM_SELF_TEST":
            check(not os.path.exists(path), "LCM_SELF_TEST (no type of ours) is left out")
            continue
        if not os.path.exists(path):
            check(False, "%s.csv written" % ch)
            continue
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        per = n_robots if ch == "SIM_TICK" or re.match(r"SIM_ACK_R\d\d-R\d\d$", ch) else 1
        check(len(rows) - 1 == n * per, "%s.csv: %d rows for %d messages x %d" % (ch, len(rows) - 1, n, per))
    with open(os.path.join(csv_dir, "STATUS_R01.csv"), newline="") as f:
        head = next(csv.reader(f))
    check(head[:3] == ["utime", "robot_id", "x_mm"] and "duty_left_permille" in head,
          "STATUS_R01.csv header: one name per column, as lcmlog.rows(): %s" % ", ".join(head[:4]))
    with open(os.path.join(csv_dir, "units.csv")) as f:
        units = {(r["file"], r["column"]): r["unit"] for r in csv.DictReader(f)}
    check(units.get(("STATUS_R01.csv", "utime")) == "us" and units.get(("STATUS_R01.csv", "x_mm")) == "mm" and
          units.get(("STATUS_R01.csv", "duty_left_permille")) == "1/1000" and
          units.get(("SIM_TICK.csv", "truth.x_mm")) == "mm",
          "units.csv: utime us, x_mm mm, duty_left_permille 1/1000, SIM_TICK truth.x_mm mm (%d columns)" % len(units))
    # The last tick's truth in the CSV is the summary's true end.
    with open(os.path.join(csv_dir, "SIM_TICK.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    for r in test_square.summary["robots"]:
        last = [x for x in rows if x["truth.robot_id"] == str(r["id"])][-1]
        d = math.hypot(float(last["truth.x_mm"]) - r["true_end"][0], float(last["truth.y_mm"]) - r["true_end"][1])
        check(d < 0.01, "R%02d last truth in SIM_TICK.csv is the summary's true end (%.4f mm apart)" % (r["id"], d))
    # The README's three lines: a run as a pandas DataFrame.
    code = ("import sys; sys.path.insert(0, 'tools/log'); import lcmlog\nimport pandas as pd\n"
            "df = pd.DataFrame(lcmlog.rows(sys.argv[1], 'STATUS_R01'))\n"
            "print(len(df), round(float(df['x_mm'].iloc[-1]), 3))\n")
    p = subprocess.run([os.path.join(ROOT, "build", "venv", "bin", "python"), "-c", code, log], capture_output=True,
                       text=True, timeout=120, cwd=ROOT)
    got = p.stdout.split()
    check(p.returncode == 0 and int(got[0]) == counts["STATUS_R01"],
          "README's pandas lines: a DataFrame of %s rows (%d statuses) %s" % (got[:1], counts["STATUS_R01"], p.stderr[-200:]))
    p = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "log", "export.py"), os.path.join(HERE, "bad", "nan.yaml")],
                       capture_output=True, text=True)
    check(p.returncode == 2 and "not an LCM log event" in p.stderr, "export of a file that is no log: exit %d, %s"
          % (p.returncode, p.stderr.strip()[:100]))


SUBSCRIBER = r"""
import collections, sys, time, lcm
lc = lcm.LCM(sys.argv[1]); n = collections.Counter()
lc.subscribe(".*", lambda ch, data: n.update([ch])).set_queue_capacity(1000000)
print("ready", flush=True)
quiet_since = time.monotonic()
while time.monotonic() - quiet_since < float(sys.argv[2]):
    if lc.handle_timeout(50) > 0:
        quiet_since = time.monotonic()
print(dict(n))
"""


def test_replay():
    """make replay paces by simulated time: a 10 s run at SPEED=5 takes about 2 s; every message is published."""
    rc, out, err, run_dir, s = run(duration_goal(os.path.join(ROOT, "scenarios", "default.yaml")), "--duration", "10")
    check(rc == 0 and s and abs(s["sim_time_s"] - 10) < 0.05, "a 10 s run (%s s, exit %d)" % (s and s["sim_time_s"], rc))
    if not run_dir:
        return
    import lcmlog
    from run import reserve_private_bus
    log = os.path.join(run_dir, "bus.lcmlog")
    counts = lcmlog.channel_counts(log)
    url, hold = reserve_private_bus()
    venv_py = os.path.join(ROOT, "build", "venv", "bin", "python")
    sub = subprocess.Popen([venv_py, "-c", SUBSCRIBER, url, "1.5"], stdout=subprocess.PIPE, text=True)
    sub.stdout.readline()
    t0 = time.monotonic()
    p = subprocess.run(["make", "--no-print-directory", "-C", ROOT, "replay", "LOG=" + log, "SPEED=5"],
                       capture_output=True, text=True, timeout=60, env=dict(os.environ, LCM_DEFAULT_URL=url))
    wall = time.monotonic() - t0
    got = eval(sub.communicate(timeout=30)[0].strip().splitlines()[-1])
    hold.close()
    check(p.returncode == 0, "make replay exits 0 (%d) %s" % (p.returncode, p.stderr.strip()[-200:]))
    print("    " + p.stdout.strip().splitlines()[-1] if p.stdout.strip() else "")
    m = re.search(r"in ([0-9.]+) s wall", p.stdout)
    own = float(m.group(1)) if m else -1
    check(1.9 <= own <= 2.3, "10 s simulated at SPEED=5 played in %.2f s (band 1.9-2.3 s)" % own)
    check(wall <= 4.0, "make replay with its start-up: %.2f s (at most 4 s)" % wall)
    missing = {ch: (n, got.get(ch, 0)) for ch, n in counts.items() if got.get(ch, 0) != n}
    check(not missing, "every message of the log received: %d of %d events%s"
          % (sum(got.values()), sum(counts.values()), (", differ: %s" % missing) if missing else ""))
    # Recorded at SPEED=max (the run above took well under 10 s), replayed at its own pace anyway.
    check(s["wall_time_s"] < 5, "the log was recorded faster than real time (%.2f s wall for 10 s)" % s["wall_time_s"])


def test_firmware_rebuilds():
    """make firmware with a changed make variable (F_CPU, ROBOT_ID, BOARD) rebuilds what it changes, and only then."""
    build = os.path.join(RUNS, "fw-build")      # a build folder of its own: firmware-check may run beside us
    shutil.rmtree(build, ignore_errors=True)    # from scratch: a robot folder of an earlier run would be up to date
    def fw(*args):
        p = subprocess.run(["make", "--no-print-directory", "-C", ROOT, "firmware", "TARGET=atmega16", "BUILD=" + build,
                            "V=1"] + list(args), capture_output=True, text=True, timeout=600)
        compiles = [l for l in p.stdout.splitlines() if l.startswith("avr-gcc") and " -c " in l]
        return p.returncode, compiles
    rc, first = fw()
    check(rc == 0 and len(first) > 5 and os.path.exists(os.path.join(build, "avr", "generic", "r1", "robot.hex")),
          "first make firmware: exit %d, %d objects compiled, build/avr/generic/r1/robot.hex" % (rc, len(first)))
    rc, again = fw()
    check(rc == 0 and not again, "same variables again: %d objects recompiled (0)" % len(again))
    rc, fcpu = fw("F_CPU=16000000UL")
    check(rc == 0 and len(fcpu) == len(first) and all("-DF_CPU=16000000UL" in l for l in fcpu),
          "F_CPU=16000000UL: %d of %d objects recompiled with it" % (len(fcpu), len(first)))
    rc, rid = fw("F_CPU=16000000UL", "ROBOT_ID=2")
    check(rc == 0 and len(rid) == 1 and "main_avr.c" in rid[0] and "-DAVR_ROBOT_ID=2" in rid[0],
          "ROBOT_ID=2: %d object compiled (main_avr.c alone, with -DAVR_ROBOT_ID=2)" % len(rid))
    rc, same = fw("F_CPU=16000000UL", "ROBOT_ID=2")
    check(rc == 0 and not same, "unchanged again: %d recompiled (0)" % len(same))
    rc, spark = fw("BOARD=sparkv", "ROBOT_ID=2")
    check(rc == 0 and len(spark) == len(first) and all("-DF_CPU=7372800UL" in l for l in spark) and
          os.path.exists(os.path.join(build, "avr", "sparkv", "r2", "robot.hex")),
          "BOARD=sparkv ROBOT_ID=2: %d objects at 7.3728 MHz into build/avr/sparkv/r2/" % len(spark))
    # the image's mode list (docs/modes.md): a name without its file is refused before any compile
    p = subprocess.run(["make", "--no-print-directory", "-C", ROOT, "firmware", "BOARD=uno", "ROBOT_MODES=formation,bogus",
                        "BUILD=" + build], capture_output=True, text=True, timeout=600)
    check(p.returncode == 2 and "ROBOT_MODES: no mode 'bogus'" in p.stderr and
          not any(l.startswith("avr-gcc") for l in p.stdout.splitlines()),
          "ROBOT_MODES=formation,bogus: exit %d (2), %r, nothing compiled" % (p.returncode, p.stderr.strip()[-120:]))

# ---- launcher, run isolation and the command center's input checks (issue 8, host side) ----

DEFAULT = os.path.join(ROOT, "scenarios", "default.yaml")
VENV_PY = os.path.join(ROOT, "build", "venv", "bin", "python")


def alone_hash():
    """The default scenario's truth hash when it runs alone (test_square's, or a run now)."""
    first = getattr(test_square, "summary", None)
    if first:
        return first["truth_hash"]
    rc, out, err, run_dir, s = run(DEFAULT)
    return s and s["truth_hash"]


def test_parallel_runs():
    """Five runs of the default scenario started together: each has a bus and a folder of its own and the hash it has alone."""
    want = alone_hash()
    results = [None] * 5

    def one(i):
        results[i] = run(DEFAULT)
    threads = [threading.Thread(target=one, args=(i,)) for i in range(5)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    urls, dirs = set(), set()
    for i, (rc, out, err, run_dir, s) in enumerate(results):
        check(rc == 0 and s is not None and s["truth_hash"] == want,
              "parallel run %d: exit %d, hash %s == alone %s %s" % (i, rc, s and s["truth_hash"], want,
                                                                   err.strip()[-200:] if rc else ""))
        if run_dir:
            dirs.add(run_dir)
            with open(os.path.join(run_dir, "bus.url")) as f:
                urls.add(f.read().strip())
            check(s is not None and s.get("bus_url") in urls, "run %d: summary.json names its bus %s"
                  % (i, s and s.get("bus_url")))
        check(re.search(r"^run bus: udpm://", out, re.M) is not None, "run %d prints its bus" % i)
    check(len(dirs) == 5 and len(urls) == 5, "5 run folders and 5 buses: %d, %d" % (len(dirs), len(urls)))


def test_launcher_flags():
    """Bad launcher flags and a missing scenario: a clear message, exit 2, no run folder made."""
    runs = os.path.join(RUNS, "flags")
    os.makedirs(runs, exist_ok=True)
    before = set(os.listdir(runs))
    cases = [(["--robots-per-process", "-1"], "--robots-per-process: '-1'"),
             (["--speed", "0.001"], "--speed: '0.001'"), (["--speed", "fast"], "--speed: 'fast'"),
             (["--duration", "abc"], "--duration: 'abc'"), (["--duration", "nan"], "--duration: 'nan'"),
             (["--duration", "-5"], "--duration: '-5'"), (["--seed", "-1"], "--seed: '-1'")]
    for args, msg in cases:
        p = subprocess.run(RUN + [DEFAULT, "--runs-dir", runs] + args, capture_output=True, text=True, timeout=60)
        check(p.returncode == 2 and msg in p.stderr, "%s: exit %d, %s" % (" ".join(args), p.returncode, p.stderr.strip()))
    p = subprocess.run(RUN + [os.path.join(HERE, "no_such.yaml"), "--runs-dir", runs], capture_output=True, text=True)
    check(p.returncode == 2 and "no such scenario file" in p.stderr,
          "missing scenario: exit %d, %s" % (p.returncode, p.stderr.strip()))
    check(set(os.listdir(runs)) == before, "no run folder made: %s" % sorted(set(os.listdir(runs)) - before))


def run_processes(run_dir):
    """pids of processes whose command line names run_dir (every process of that run does)."""
    pids = []
    for pid in os.listdir("/proc"):
        if pid.isdigit():
            try:
                with open("/proc/%s/cmdline" % pid, "rb") as f:
                    if run_dir.encode() in f.read():
                        pids.append(int(pid))
            except OSError:
                pass
    return pids


def test_launcher_signals():
    """SIGKILL, SIGHUP, SIGQUIT, SIGTERM to the launcher mid-run: no process of the run after 2 s, a readable log, a summary."""
    runs = os.path.join(RUNS, "signals")
    for sig in (signal.SIGKILL, signal.SIGHUP, signal.SIGQUIT, signal.SIGTERM):
        before = set(os.listdir(runs)) if os.path.isdir(runs) else set()
        p = subprocess.Popen(RUN + [DEFAULT, "--speed", "1", "--quiet", "--no-plots", "--runs-dir", runs],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        run_dir = None
        t0 = time.monotonic()
        while time.monotonic() - t0 < 10 and not run_dir:
            new = set(os.listdir(runs)) - before if os.path.isdir(runs) else set()
            run_dir = os.path.join(runs, new.pop()) if new else None
            time.sleep(0.1)
        time.sleep(1.5)   # mid-run: the default scenario takes 43 s at speed 1
        alive = run_dir and len(run_processes(run_dir))
        p.send_signal(sig)
        try:
            out, err = p.communicate(timeout=15)
        except subprocess.TimeoutExpired:
            p.kill()
            out, err = p.communicate()
        time.sleep(2.0)
        left = run_processes(run_dir) if run_dir else []
        name = signal.Signals(sig).name
        check(run_dir is not None and alive >= 4 and not left,   # logger, robots, cc, arena
              "%s: %s processes running before, %d left 2 s after (%s)" % (name, alive, len(left), left))
        if not run_dir:
            continue
        try:
            counts = lcmlog.channel_counts(os.path.join(run_dir, "bus.lcmlog"))
        except Exception as e:   # noqa: BLE001 (any failure to read is the finding)
            counts = {"error": str(e)}
        check(counts.get("SIM_TICK", 0) >= 50, "%s: log readable, %s SIM_TICKs" % (name, counts.get("SIM_TICK", counts)))
        sp = os.path.join(run_dir, "summary.json")
        summary = json.load(open(sp)) if os.path.exists(sp) else None
        if sig == signal.SIGKILL:   # the arena writes it on the SIGTERM the kernel sends it for us
            print("    SIGKILL: summary.json %s" % ("written: %s" % summary["result"] if summary else "not written"))
        else:
            check(p.returncode == 130 and summary is not None and summary["result"] == "interrupted",
                  "%s: exit %d (130), summary.json result %s" % (name, p.returncode, summary and summary["result"]))


STATUS_FORGER = r"""
import math, struct, sys, time
sys.path.insert(0, sys.argv[2])
import lcm
from ftb import robot_status_t, sim_tick_t
l = lcm.LCM(sys.argv[1])
other = sim_tick_t()   # a tick of another run: the run's id + 1, tick 1000
other.run_id, other.tick, other.utime, other.period_us = int(sys.argv[4]) + 1, 1000, 10**7, 10000
other.n_robots, other.robots, other.truth, other.n_radio, other.radio, other.n_objects, other.objects = 0, [], [], 0, [], 0, []
def status(**kw):
    m = robot_status_t()
    m.robot_id, m.utime = 1, 0
    for k, v in kw.items():
        setattr(m, k, v)
    return m.encode()
forged = [("STATUS_R01", status(next_task_seq=-30000)), ("STATUS_R01", status(next_task_seq=-1)),
          ("STATUS_R01", status(next_task_seq=30000)), ("STATUS_R01", status(queued=100)),
          ("STATUS_R01", status(x_mm=float("nan"))), ("STATUS_R01", status(theta_rad=float("inf"))),
          ("STATUS_R02", status(robot_id=1)), ("STATUS_R01", status(robot_id=77)),
          ("STATUS_R01", status(active_kind=9)), ("STATUS_R01", status(utime=10**15)),
          ("SIM_TICK", other.encode())]
n = int(sys.argv[3])
t0 = time.monotonic()
for i in range(n):
    ch, data = forged[i % len(forged)]
    l.publish(ch, data)
    time.sleep(0.002)
print(n, time.monotonic() - t0)
"""


def test_forged_status():
    """Forged statuses (next_task_seq -30000 and -1, NaN, wrong ids, a future time) and another run's SIM_TICK at a live run, unsigned as an outsider's: each dropped as unsigned and counted by channel, no crash, the run as alone."""
    want = alone_hash()
    runs = os.path.join(RUNS, "forged")
    os.makedirs(runs, exist_ok=True)
    before = set(os.listdir(runs))
    # speed 3: the run (43 s simulated, ~14 s wall) outlives the forger (a Python start and ~1 s of
    # sending) even on a loaded machine; at speed 8 (5 s) a CI run ended with 199 forgeries unsent.
    p = subprocess.Popen(RUN + [DEFAULT, "--speed", "3", "--quiet", "--no-plots", "--runs-dir", runs],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    url, t0 = None, time.monotonic()
    while url is None and time.monotonic() - t0 < 10:
        new = set(os.listdir(runs)) - before
        f = new and os.path.join(runs, sorted(new)[0], "bus.url")
        if f and os.path.exists(f):
            url = open(f).read().strip() or None
        time.sleep(0.05)
    check(url is not None, "the run's bus.url names its bus: %s" % url)
    run_id = open(os.path.join(os.path.dirname(f), "run.id")).read().strip() if url else "0"
    time.sleep(1.0)
    sent = 550
    q = subprocess.run([VENV_PY, "-c", STATUS_FORGER, url, os.path.join(ROOT, "build", "lcmtypes", "python"), str(sent),
                        run_id],
                       capture_output=True, text=True, timeout=60)
    check(q.returncode == 0, "forger sent %s messages (in s) %s" % (q.stdout.strip(), q.stderr.strip()[-200:]))
    check(p.poll() is None, "the run was still going when the forger had sent its last message "
          "(else the counts below cannot hold)")
    out, err = p.communicate(timeout=120)
    check(p.returncode == 0, "run with forged statuses exits 0 (got %d) %s" % (p.returncode, err.strip()[-300:]))
    # (the field checks behind the signature: fuzz_cc and the unit tests; an outsider's message never gets there)
    check("cc: STATUS_R01: ignored: unsigned: " in err,
          "cc names the reason, unsigned: %s" % [l for l in err.splitlines() if "STATUS_R01: ignored" in l][:1])
    lines = [l for l in err.splitlines() if l.startswith("cc: STATUS_R01: ignored")]
    took = float(q.stdout.split()[1]) if len(q.stdout.split()) > 1 else 1.0   # ~1.1 s quiet, longer under load
    check(1 <= len(lines) <= 2 + int(took + 1),
          "reported rate-limited (a line a second at most): %d lines for STATUS_R01 over %.1f s of forgery" % (
              len(lines), took))
    counts = {m.group(1): int(m.group(2)) for m in re.finditer(r"^cc: bad messages: (\S+) (\d+)", err, re.M)}
    check(counts.get("STATUS_R01", 0) + counts.get("STATUS_R02", 0) == sent * 10 // 11,
          "cc counted all %d forged statuses: %s" % (sent * 10 // 11, counts))
    check(counts.get("SIM_TICK", 0) == sent // 11, "cc counted the %d unsigned SIM_TICKs: %s"
          % (sent // 11, counts.get("SIM_TICK")))
    m = re.search(r"^run folder: (.*)$", out, re.M)
    s = json.load(open(os.path.join(m.group(1), "summary.json"))) if m else None
    check(s is not None and s["truth_hash"] == want and all(r["tasks_done"] == 8 for r in s["robots"]),
          "the run is the one it is alone: hash %s == %s, tasks %s" % (
              s and s["truth_hash"], want, s and [r["tasks_done"] for r in s["robots"]]))


def many_robots_scenario(n):
    """A scenario of n robots on a grid, each a short square side and a turn."""
    path = os.path.join(RUNS, "robots%d.yaml" % n)
    side = int(math.ceil(math.sqrt(n)))
    lines = ["name: robots%d" % n, "seed: 5", "duration_s: 8", "arena: {x_mm: [0, %d], y_mm: [0, %d], walls: true}"
             % (side * 400 + 400, side * 400 + 400), "robots:"]
    for i in range(n):
        lines += ["  - id: %d" % (i + 1),
                  "    start: {x_mm: %d, y_mm: %d, theta_deg: 0}" % (300 + 400 * (i % side), 300 + 400 * (i // side)),
                  "    tasks: [{straight_mm: 150}, {rotate_deg: 90}]"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def test_64_robots():
    """64 robots, all in one process and one process each: every robot reports to the end and finishes; nothing lost."""
    path = many_robots_scenario(64)
    hashes = {}
    for per in ("0", "1"):
        t0 = time.monotonic()
        rc, out, err, run_dir, s = run(path, "--robots-per-process", per, timeout=600)
        wall = time.monotonic() - t0
        layout = "one process" if per == "0" else "a process per robot"
        check(rc == 0 and s is not None and s["end_reason"] == "all tasks done",
              "64 robots, %s: exit %d, %s (%.1f s wall) %s" % (layout, rc, s and s["end_reason"], wall,
                                                              err.strip()[-300:] if rc else ""))
        if s:
            done = sum(r["tasks_done"] == r["tasks_total"] for r in s["robots"])
            check(len(s["robots"]) == 64 and done == 64, "%s: %d of 64 robots finished" % (layout, done))
            hashes[per] = s["truth_hash"]
        check("stopped reporting" not in err and "lost" not in err.lower(),
              "%s: no robot stopped reporting, nothing reported lost" % layout)
    check(len(hashes) == 2 and hashes["0"] == hashes["1"], "same run in both layouts: %s" % hashes)


def test_kinematic_arena():
    """physics: kinematic: the default scenario through the real launcher and lockstep, deterministic, ends on the commanded poses."""
    with open(os.path.join(ROOT, "scenarios", "default.yaml")) as f:
        text = f.read()
    path = os.path.join(RUNS, "default_kinematic.yaml")
    with open(path, "w") as f:
        f.write(text.replace("name: default", "name: default_kinematic") + "\nphysics: {engine: kinematic, step_ms: 1}\n")
    got = []
    for _ in range(2):
        rc, out, err, run_dir, s = run(path)
        check(rc == 0 and s is not None and s["result"] == "ok", "kinematic run exits 0 (%d) %s" % (rc, err.strip()[-300:]))
        if not s:
            return
        got.append(s)
    check(got[0]["truth_hash"] == got[1]["truth_hash"], "same seed, same truth hash: %s %s"
          % (got[0]["truth_hash"], got[1]["truth_hash"]))
    for r in got[0]["robots"]:
        check(r["tasks_done"] == 8 and r["end_error_mm"] <= 5,
              "R%02d 8/8 tasks, true end within 5 mm of commanded: %d, %.2f mm" % (r["id"], r["tasks_done"], r["end_error_mm"]))
    print("    realtime factor %.0fx, %.1f us per tick" % (got[0]["realtime_factor"], got[0]["time_per_tick_us"]["total"]))


def test_docs_stand_alone():
    """The repository stands on its own: every document it cites exists in it, none points outside."""
    files = subprocess.run(["git", "-C", ROOT, "ls-files"], capture_output=True, text=True).stdout.split()
    outside, missing, cited = [], [], set()
    for f in files:
        path = os.path.join(ROOT, f)
        if not os.path.isfile(path) or f.startswith("docs/img/"):
            continue
        try:
            text = open(path, encoding="utf-8").read()
        except UnicodeDecodeError:
            continue
        for n, line in enumerate(text.splitlines(), 1):
            if re.search(r"\.\./shared|shared/(docs|seeds)", line):
                outside.append("%s:%d" % (f, n))
            for ref in re.findall(r"(?<![\w./-])((?:[\w-]+/)*[\w-]+\.md)\b", line):
                cited.add(ref)
                if not any(os.path.exists(os.path.join(base, ref)) for base in (ROOT, os.path.dirname(path))):
                    missing.append("%s:%d: %s" % (f, n, ref))
    check(not outside, "no path into the design notes outside the repository: %s" % (outside[:5] or "none"))
    check(not missing, "every cited document exists (%d cited): %s" % (len(cited), missing[:5] or "all found"))


def test_paper000_kinematic():
    """Paper 000's coord loop (issue 10) on the arena's kinematic engine (make exp-000-kin, run.py --kinematic: the
    walls and O1 as its static obstacles), in one process: S000-1's switches, tracking, determinism, the bus's truth hash."""
    sys.path.insert(0, os.path.join(ROOT, "tools", "exp"))
    import exp_000
    path = exp_000.SCENARIO
    runs = [run(path, "--in-process", "--kinematic", "--seed", seed) for seed in ("1", "1", "2")]
    for rc, out, err, run_dir, s in runs:
        check(rc in (0, 1) and s is not None and s["end_reason"].startswith("duration reached"),
              "runs to its duration in one process (exit %d) %s" % (rc, err.strip()[-200:]))
    if not all(r[4] for r in runs):
        return
    h = [r[4]["truth_hash"] for r in runs]
    check(h[0] == h[1] and h[1] != h[2], "same seed same truth hash, another seed another: %s" % h)
    rc, out, err, run_dir, bus = run(path, "--kinematic", "--seed", "1")
    check(bus is not None and bus["truth_hash"] == h[0], "over the bus the same truth hash: %s and %s"
          % (bus and bus["truth_hash"], h[0]))
    sw = exp_000.switches(os.path.join(runs[0][3], "bus.lcmlog"), path)
    check(sw and sw[0][1] == "column" and 10.0 <= sw[0][0] <= 20.0 and sw[0][2] != "cc",
          "line -> column near the road between 10 and 20 s (the reconstruction's noise-free 12 s), decided by a "
          "robot: %s" % sw)
    v1, v2 = runs[0][4]["validator"], runs[2][4]["validator"]
    walls = sum(v["robot_wall_contacts"] + v["robot_obstacle_contacts"] for v in (v1, v2))
    check(0 < walls < 40 and v1["contacts_recorded"],
          "the walls and O1 are there: %d wall and %d obstacle contacts recorded in seeds 1 and 2 (the paper's laws "
          "touch them)" % (v1["robot_wall_contacts"] + v2["robot_wall_contacts"],
                           v1["robot_obstacle_contacts"] + v2["robot_obstacle_contacts"]))
    rows = exp_000.arena_rows(os.path.join(runs[0][3], "bus.lcmlog"))
    last = rows[2][-1]
    check(math.hypot(last["tx"] - 1800, last["ty"] - 50) < 100,
          "the target's true end within 100 mm of the paper's final (180, 5) cm: (%.0f, %.0f) mm"
          % (last["tx"], last["ty"]))
    for rid in exp_000.FOLLOWERS:
        best = min(exp_000.slot_error_mm(r) for r in rows[rid] if r["formation"] > 0)
        check(best < 100, "R%d comes within 10 cm of its slot: closest %.0f mm" % (rid, best))


VENV_PY = os.path.join(ROOT, "build", "venv", "bin", "python")
PEER = os.path.join(HERE, "lockstep_peer.py")


def log_ticks(run_dir):
    """Per SIM_TICK (tick >= 0): (tick, {id: truth (x, y, th)}, {id: ranges}, [(object id, x, y, th)])."""
    code = ("import sys, json; sys.path.insert(0, %r); import lcm; from ftb import sim_tick_t\n"
            "out = []\n"
            "for ev in lcm.EventLog(sys.argv[1], 'r'):\n"
            "    if ev.channel != 'SIM_TICK': continue\n"
            "    m = sim_tick_t.decode(ev.data)\n"
            "    if m.tick < 0: continue\n"
            "    out.append([m.tick, {t.robot_id: [t.x_mm, t.y_mm, t.theta_rad] for t in m.truth},\n"
            "                {r.robot_id: list(r.range_mm) for r in m.robots},\n"
            "                [[o.object_id, o.x_mm, o.y_mm, o.theta_rad] for o in m.objects]])\n"
            "print(json.dumps(out))\n" % os.path.join(ROOT, "build", "lcmtypes", "python"))
    p = subprocess.run([VENV_PY, "-c", code, os.path.join(run_dir, "bus.lcmlog")], capture_output=True,
                       text=True, timeout=300)
    if p.returncode:
        raise RuntimeError(p.stderr)
    seen, ticks = set(), []
    for t, truth, ranges, objects in json.loads(p.stdout):
        if t not in seen:   # a retransmitted tick is the same tick
            seen.add(t)
            ticks.append((t, {int(k): v for k, v in truth.items()}, {int(k): v for k, v in ranges.items()}, objects))
    return sorted(ticks, key=lambda x: x[0])


def test_obstacle_stop():
    """A robot driven 1000 mm at a box 500 mm ahead stops at its face; the validator counts the contact; the range ray sees the box."""
    rc, out, err, run_dir, s = run(scn("obstacle_box"))
    check(rc == 1 and s is not None and s["result"] == "failed",
          "unfinished run against a box fails with exit 1 (got %d, %s)" % (rc, s and s["result"]))
    if not s:
        return
    front_mm, face_x, noise = 0.25 * 150, 800.0, 5.0    # axle to chassis front (default model), box face, sensor
    x_end = s["robots"][0]["true_end"][0]
    check(abs(x_end - (face_x - front_mm)) <= 20, "stops at the face: axle at x %.1f mm, face %.0f minus front %.1f "
          "= %.1f (+- 20)" % (x_end, face_x, front_mm, face_x - front_mm))
    v = s["validator"]
    check(v["robot_obstacle_contacts"] == 1 and v["first_contact"] and v["first_contact"]["b"] == "obstacles[0]",
          "one robot-obstacle contact, with the box: %s, first %s" % (v["robot_obstacle_contacts"], v["first_contact"]))
    check("robot_obstacle_contacts 1 > limit 0" in s["end_reason"] and "R01 reports 0/1 tasks done" in s["end_reason"],
          "the result names the contact and the unfinished task: %s" % s["end_reason"])
    check(v["saturation_s"] > 1, "the stalled robot's duty saturates: %.2f s at the limit" % v["saturation_s"])
    check_plot(run_dir, "(3 obstacles, 0 objects)")
    ticks = log_ticks(run_dir)
    t_contact = v["first_contact"]["t_s"]
    errs = []
    for t, truth, ranges, _ in ticks:
        if (t + 1) * 0.01 >= t_contact - 0.05:
            break
        x = truth[1][0]
        errs.append(ranges[1][0] - (face_x - (x - front_mm)))   # the ray starts at the chassis centre
    mean = sum(errs) / max(1, len(errs))
    sd = math.sqrt(sum((e - mean) ** 2 for e in errs) / max(1, len(errs) - 1))
    check(len(errs) > 100 and max(abs(e) for e in errs) <= 4 * noise and abs(mean) < 1.0 and 0.7 * noise < sd < 1.3 * noise,
          "forward range before contact = true distance to the face + noise: %d readings, mean error %.2f mm, "
          "sd %.2f mm (noise %.0f), worst %.1f mm" % (len(errs), mean, sd, noise, max(abs(e) for e in errs) if errs else 0))


def test_push_object():
    """A robot pushing the Drill object 300 mm moves it at least 250 mm; summary.json and SIM_TICK show it."""
    rc, out, err, run_dir, s = run(scn("push"))
    check(rc == 0 and s is not None and s["result"] == "ok", "push run exits 0 (%d) %s" % (rc, err.strip()[-300:]))
    if not s:
        return
    o = s["objects"][0]
    check(o["name"] == "drill" and o["moved_mm"] >= 250, "the object moved %.1f mm (>= 250): %s -> %s"
          % (o["moved_mm"], o["start_mm"], o["end_mm"]))
    last = log_ticks(run_dir)[-1][3]
    check(last and abs(last[0][1] - o["end_mm"][0]) < 5, "SIM_TICK.objects[] carries its true pose: x %.1f"
          % (last[0][1] if last else float("nan")))
    check(s["validator"]["robot_obstacle_contacts"] == 0, "pushing is not an obstacle contact")
    check_plot(run_dir, "(0 obstacles, 1 objects)")


def check_plot(run_dir, want):
    """tools/log/plot_run.py draws the run's world: its report names what it drew."""
    p = subprocess.run([VENV_PY, os.path.join(ROOT, "tools", "log", "plot_run.py"), run_dir], capture_output=True, text=True,
                       timeout=300)
    check(p.returncode == 0 and want in p.stdout and os.path.exists(os.path.join(run_dir, "path.png")),
          "path.png drawn with the world %s: %s" % (want, p.stdout.strip() or p.stderr.strip()[-200:]))


def test_head_on():
    """Two robots driving head-on: a robot-robot contact, negative separation, and the run fails naming them."""
    rc, out, err, run_dir, s = run(scn("head_on"))
    check(rc == 1 and s and s["result"] == "failed", "head-on run fails with exit 1 (%d)" % rc)
    if not s:
        return
    v = s["validator"]
    check(v["robot_robot_contacts"] == 1 and v["first_contact"]["a"] == "R01" and v["first_contact"]["b"] == "R02",
          "one robot-robot contact, R01 and R02: %s at %s" % (v["robot_robot_contacts"], v["first_contact"]))
    check(v["min_separation_mm"] < 0 and "min_separation_mm" in s["end_reason"],
          "min separation %.1f mm (footprint %.1f mm) breaks the 50 mm limit: %s"
          % (v["min_separation_mm"], v["min_separation"]["footprint_radius_mm"], s["end_reason"]))


def run_peer_arena(scenario, name, *flags, env_extra=None):
    """The real arena on a bus of its own, the robots and command center stood in by lockstep_peer.py."""
    url = "udpm://239.255.98.%d:%d?ttl=0" % (os.getpid() % 250 + 1, 40000 + (os.getpid() + len(name)) % 20000)
    summary = os.path.join(RUNS, name + ".summary.json")
    if os.path.exists(summary):
        os.remove(summary)
    with open(scenario) as f:
        ids = ",".join(str(i) for i in re.findall(r"(?:- |{)id: (\d+)", f.read()))
    peer = subprocess.Popen([VENV_PY, PEER, url, ids] + list(flags), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    time.sleep(0.5)
    env = dict(os.environ, FTB_RUN_ID="4242", **(env_extra or {}))
    a = subprocess.run([os.path.join(ROOT, "build", "bin", "arena"), "--scenario", scenario, "--lcm", url,
                        "--speed", "max", "--summary", summary, "--quiet"], capture_output=True, text=True,
                       timeout=300, env=env)
    pout, perr = peer.communicate(timeout=60)
    got = json.loads(pout) if peer.returncode == 0 and pout.strip() else None
    s = None
    if os.path.exists(summary):
        with open(summary) as f:
            s = json.load(f)
    return a.returncode, a.stderr, s, got


def lost_seqs(summary, got, pair, sent):
    return sorted(set(sent) - set(q for q, _ in got["rx"].get(pair, [])))


def test_radio():
    """The arena as radio medium: in range heard, out of range not, losses binomial and per link from the seed."""
    base = scn("radio")
    rc, err, s, got = run_peer_arena(base, "radio", "--radio")
    check(rc == 0 and s and s["result"] == "ok" and got, "radio run exits 0 (%d) %s" % (rc, err.strip()[-300:]))
    if not (s and got):
        return
    links = {(l["from"], l["to"]): l for l in s["radio"]["links"]}
    p, n_ticks = 0.2, s["ticks"]
    for a, b in ((1, 2), (2, 1)):
        l = links[(a, b)]
        n = l["delivered"] + l["lost"]
        sd = math.sqrt(n * p * (1 - p))
        check(n >= n_ticks - 5 and abs(l["lost"] - p * n) <= 4 * sd,
              "R%02d -> R%02d (500 mm): %d delivered, %d lost of %d: %.1f %% (binomial 20 %% +- 4 sd = %.0f..%.0f)"
              % (a, b, l["delivered"], l["lost"], n, 100.0 * l["lost"] / max(1, n), p * n - 4 * sd, p * n + 4 * sd))
        heard = got["rx"].get("%d-%d" % (a, b), [])
        check(len(heard) == l["delivered"], "R%02d heard in SIM_TICK what summary.json counts: %d == %d"
              % (b, len(heard), l["delivered"]))
        check(all(t - q == 3 for q, t in heard), "each delivered 3 ticks after sending (latency 25 ms, 10 ms ticks)")
    for a, b in ((1, 3), (3, 1), (2, 3), (3, 2)):
        l = links[(a, b)]
        check(l["delivered"] == 0 and l["lost"] == 0 and "%d-%d" % (a, b) not in got["rx"],
              "R%02d -> R%02d (out of range): nothing delivered, nothing lost (%d, %d)" % (a, b, l["delivered"], l["lost"]))
    sent = list(range(1, n_ticks))
    first = lost_seqs(s, got, "1-2", sent)
    # The same seed with hostile traffic mixed in: the same messages lost; the attacks refused.
    rc, err, s2, got2 = run_peer_arena(base, "radio_hostile", "--radio", "--hostile")
    check(rc == 0 and s2 and got2, "hostile radio run exits 0 (%d) %s" % (rc, err.strip()[-300:]))
    if s2 and got2:
        check(lost_seqs(s2, got2, "1-2", sent) == first,
              "same seed, other traffic: the same %d messages lost on R01 -> R02" % len(first))
        r1 = (got2["truth_first"]["1"], got2["truth_last"]["1"])
        check(math.hypot(r1[1][0] - r1[0][0], r1[1][1] - r1[0][1]) < 0.01,
              "full duty for R01 on SIM_ACK_EVIL, SIM_ACK_CC, with another run_id, from the future, out of range: "
              "R01 never moved (%s -> %s)" % tuple(r1))
        rows = {(r["channel"], r["why"]): r["count"] for r in s2["rejected_messages"]}
        want = [("SIM_ACK_EVIL", "robot hosted by another process"),
                ("SIM_ACK_CC", "motor commands from a process hosting no robot"),
                ("SIM_ACK_R01", "another run_id"), ("SIM_ACK_R01", "tick from the future"),
                ("SIM_ACK_R01", "duty out of [-1000, 1000]"), ("RADIO_R01", "a float is NaN or infinite"),
                ("RADIO_R01", "from_id does not match the channel"), ("RADIO_R98", "sender not a robot of the scenario")]
        for key in want:
            check(rows.get(key, 0) >= n_ticks - 5, "%s: '%s' counted every tick (%d)" % (key[0], key[1], rows.get(key, 0)))
        lines = [l for l in err.splitlines() if "ignored" in l]
        check(0 < len(lines) <= 8 * (2 + s2["wall_time_s"] + 1),
              "rejections reported rate-limited: %d lines for %d messages in %.1f s" % (
                  len(lines), sum(rows.values()), s2["wall_time_s"]))
    # Another seed: other messages lost.
    with open(base) as f:
        text = f.read()
    other = os.path.join(RUNS, "radio_seed6.yaml")
    with open(other, "w") as f:
        f.write(text.replace("seed: 5", "seed: 6"))
    rc, err, s3, got3 = run_peer_arena(other, "radio_seed6", "--radio")
    if s3 and got3:
        check(lost_seqs(s3, got3, "1-2", sent) != first, "seed 6 loses other messages on R01 -> R02 (%d lost)"
              % len(lost_seqs(s3, got3, "1-2", sent)))
    else:
        check(False, "seed 6 radio run (%d) %s" % (rc, err.strip()[-300:]))


FORGER = r"""
import sys, time
sys.path.insert(0, sys.argv[2])
import lcm
from ftb import sim_ack_t, sim_tick_t, robot_status_t
lc = lcm.LCM(sys.argv[1])
claim = sys.argv[3] == "status"
end = time.time() + 60
def on_tick(ch, data):
    m = sim_tick_t.decode(data)
    if m.tick < 1:
        return
    if claim:   # impostor statuses: every robot 'done', at its start pose
        for t in m.truth:
            s = robot_status_t()
            s.utime, s.robot_id, s.tasks_done = m.utime, t.robot_id, {1: 2, 2: 1}[t.robot_id]
            s.x_mm, s.y_mm, s.theta_rad = t.x_mm, t.y_mm, t.theta_rad
            lc.publish("STATUS_R%02d" % t.robot_id, s.encode())
    if claim and m.tick < 55:   # between two real statuses (every 10 ticks): ours is the last word
        return
    a = sim_ack_t()
    a.utime, a.run_id, a.tick, a.flags, a.n_robots, a.robot_ids, a.motors = m.utime, m.run_id, m.tick, 1, 0, [], []
    lc.publish("SIM_ACK_CC", a.encode())
lc.subscribe("SIM_TICK", on_tick)
print("ready", flush=True)
while time.time() < end:
    lc.handle_timeout(100)
"""


def test_forged_done():
    """A forged SIM_ACK_CC with FLAG_DONE, alone or with impostor statuses claiming every task: never a wrong 'ok'."""
    for mode in ("flag", "status"):
        url = "udpm://239.255.96.%d:%d?ttl=0" % (os.getpid() % 250 + 1, 30000 + (os.getpid() + len(mode)) % 20000)
        forger = subprocess.Popen([VENV_PY, "-c", FORGER, url, os.path.join(ROOT, "build", "lcmtypes", "python"), mode],
                                  stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        try:
            forger.stdout.readline()   # "ready": subscribed (a fixed sleep lost the race on a loaded machine)
            # paced (SPEED=2): at max speed a loaded machine ends the run before the Python forger answers a tick
            p = subprocess.run(RUN + [scn("short"), "--speed", "2", "--quiet", "--no-plots", "--runs-dir", RUNS,
                                      "--lcm-url", url], capture_output=True, text=True, timeout=120)
        finally:
            forger.terminate()
            forger.wait(5)
        m = re.search(r"^run folder: (.*)$", p.stdout, re.M)
        s = None
        if m:
            with open(os.path.join(m.group(1), "summary.json")) as f:
                s = json.load(f)
        # The forged flag is a race with the command center's real ack of the same tick: when the real
        # one is taken, the forgery is a stale repeat and the run ends when the robots truly finish
        # (the short scenario takes 4.4 s; the forger claims done from 0.01 s or 0.55 s). Then "ok"
        # is honest, and the truth must show every task done; any earlier end must be "failed".
        truly_done = s is not None and s["sim_time_s"] >= 4.0 and all(
            r["tasks_done"] == r["tasks_total"] and r["end_error_mm"] <= 20 for r in s["robots"])
        if s and s["result"] == "ok":
            check(p.returncode == 0 and truly_done,
                  "forged done (%s) ignored: ok only because the truth shows every task done at %.2f s: %s"
                  % (mode, s["sim_time_s"], [(r["id"], r["tasks_done"], r["end_error_mm"]) for r in s["robots"]]))
            continue
        check(p.returncode == 1 and s and s["result"] == "failed",
              "forged done (%s): exit %d, result %s: %s" % (mode, p.returncode, s and s["result"], s and s["end_reason"]))
        if s:
            # With impostors, which status the arena heard last is a race with the robot's own:
            # either the truth refutes the impostor's claim, or the robot's real count shows.
            want = ("reports 0/2 tasks done",) if mode == "flag" else ("true end is", "reports 0/2 tasks done")
            check(any(w in s["end_reason"] for w in want),
                  "(%s) the result names the robot and why: %s" % (mode, s["end_reason"]))


def test_bad_inputs():
    """Not a file, a directory, 100k nested '[', several documents: a clear error, exit 2, in bounded time."""
    fifo = os.path.join(RUNS, "fifo.yaml")
    if not os.path.exists(fifo):
        os.mkfifo(fifo)
    deep = os.path.join(RUNS, "deep.yaml")
    with open(deep, "w") as f:
        f.write("name: deep\nseed: " + "[" * 100000 + "\n")
    cases = [(fifo, fifo + ": cannot open: not a regular file"), (RUNS, RUNS + ": cannot open: is a directory"),
             (deep, deep + ":2: (yaml): nested deeper than 32 levels")]
    for path, expect in cases:
        # the loader itself (every process uses it), then the launcher, which may refuse first
        t0 = time.monotonic()
        p = subprocess.run([os.path.join(ROOT, "build", "bin", "scenario-check"), path], capture_output=True,
                           text=True, timeout=30)
        dt = time.monotonic() - t0
        check(p.returncode == 2 and p.stderr.strip().startswith(expect) and dt < 2,
              "scenario-check %s: exit %d in %.2f s, '%s'" % (os.path.basename(path), p.returncode, dt,
                                                              p.stderr.strip()[:160]))
        t0 = time.monotonic()
        p = subprocess.run(RUN + [path, "--speed", "max", "--private-bus", "--runs-dir", RUNS], capture_output=True,
                           text=True, timeout=30)
        dt = time.monotonic() - t0
        check(p.returncode == 2 and path in p.stderr and dt < 5,
              "run.py %s: exit %d in %.2f s, '%s'" % (os.path.basename(path), p.returncode, dt, p.stderr.strip()[:160]))


def test_p3dx_model():
    """Named robot model: robot_model: p3dx drives in the ODE arena; the run folder has it written out."""
    rc, out, err, run_dir, s = run(os.path.join(ROOT, "scenarios", "p3dx_check.yaml"))
    check(rc == 0 and s is not None, "p3dx_check exits 0 (%d) %s" % (rc, err.strip()[-300:]))
    if not s:
        return
    r = s["robots"][0]
    check(r["tasks_done"] == 2, "R01 did 2/2 tasks (%d)" % r["tasks_done"])
    check(r["end_error_mm"] <= 5, "R01 true end within 5 mm after 3.5 m (1000 and 400 mm/s): %.1f mm"
          % r["end_error_mm"])
    check(s["sim_time_s"] < 12, "3.5 m done in under 12 s, faster than the default model could (%.1f s)"
          % s["sim_time_s"])
    text = open(os.path.join(run_dir, "scenario.yaml")).read()
    check("wheel_radius_mm: 97.5" in text, "the run folder's scenario.yaml has the model written out")


def first_image(run_dir):
    """Gray pixels (list of rows) of the first CAMERA_IMAGE of a run."""
    code = ("import sys, io, json; sys.path.insert(0, sys.argv[2]); import lcm; from ftb import camera_image_t\n"
            "from PIL import Image\n"
            "for ev in lcm.EventLog(sys.argv[1], 'r'):\n"
            "    if ev.channel == 'CAMERA_IMAGE':\n"
            "        m = camera_image_t.decode(ev.data)\n"
            "        im = Image.open(io.BytesIO(bytes(m.data))).convert('L')\n"
            "        w, h = im.size; px = list(im.getdata())\n"
            "        print(json.dumps([px[r * w:(r + 1) * w] for r in range(h)])); break\n")
    p = subprocess.run([VENV_PY, "-c", code, os.path.join(run_dir, "bus.lcmlog"),
                        os.path.join(ROOT, "build", "lcmtypes", "python")], capture_output=True, text=True, timeout=300)
    return json.loads(p.stdout) if p.returncode == 0 and p.stdout.strip() else None


def test_camera_obstacles():
    """Obstacles are drawn dark in the camera's view, where they stand; the tracker still finds every robot within 5 mm."""
    with open(scn("camera")) as f:
        text = f.read() + "  publish_image: true\n"
    runs = {}
    for name, extra in (("camera_plain", ""), ("camera_obstacles",
                        "obstacles:\n"
                        "  - box: {x_mm: 150, y_mm: 1050, size_mm: [120, 80], theta_deg: 20}\n"
                        "  - cylinder: {x_mm: 1050, y_mm: 1050, radius_mm: 50}\n"
                        "  - wall: {from_mm: [1100, 150], to_mm: [1100, 350], thickness_mm: 20}\n")):
        path = os.path.join(RUNS, name + ".yaml")
        with open(path, "w") as f:
            f.write(text.replace("name: camera", "name: " + name) + extra)
        rc, out, err, run_dir, s = run(path)
        check(rc == 0 and s is not None and s["result"] == "ok", "%s run exits 0 (%d) %s" % (name, rc, err.strip()[-300:]))
        if not s:
            return
        runs[name] = run_dir
    got = camera_frames(runs["camera_obstacles"])
    if not got:
        return
    frames = got["frames"]
    errs = [e for f in frames for e in f["errs"].values()]
    complete = sum(len(f["errs"]) == 3 for f in frames)
    worst = max(e[0] for e in errs) if errs else 1e9
    check(frames and complete == len(frames) and worst <= 5.0,
          "all 3 robots in every frame (%d of %d), none mistaken for an obstacle: worst %.2f mm" % (
              complete, len(frames), worst))
    # Same seed, same noise: the first frames differ only where the obstacles stand
    # (box top left, cylinder top right, wall bottom right; image rows run along -y).
    a, b = first_image(runs["camera_plain"]), first_image(runs["camera_obstacles"])
    if not (a and b):
        return check(False, "CAMERA_IMAGE in both logs")
    h, w = len(a), len(a[0])
    quads = {"top left": 0, "top right": 0, "bottom left": 0, "bottom right": 0}
    darker = changed = 0
    for r in range(h):
        for c in range(w):
            d = b[r][c] - a[r][c]
            if abs(d) > 30:
                changed += 1
                darker += d < 0
                quads[("top " if r < h / 2 else "bottom ") + ("left" if c < w / 2 else "right")] += 1
    check(changed > 300 and darker > 0.9 * changed and quads["bottom left"] == 0 and
          min(quads["top left"], quads["top right"], quads["bottom right"]) > 50,
          "obstacles drawn dark where they stand: %d pixels changed, %d darker, by quadrant %s" % (changed, darker, quads))

def test_robots64():
    """64 robots, each acking on its own channel and broadcasting every tick: no ack, no radio message lost."""
    rc, err, s, got = run_peer_arena(scn("robots64"), "robots64", "--radio")
    check(rc == 0 and s and s["result"] == "ok" and got, "64-robot run exits 0 (%d) %s" % (rc, err.strip()[-300:]))
    if not (s and got):
        return
    # A lost ack costs a retransmission (0.2 s without it); the 30-message queue LCM
    # gives a subscription by default lost acks from 31 senders on, in most ticks.
    # A peer that is not scheduled for 0.2 s (a loaded machine) costs one too: allow 1 %.
    check(s["retransmits"] <= 3 and s["ticks"] == 300, "every ack of 65 participants in every tick: %d ticks "
          "sent again in %d (at most 1 %%; %.1f s wall)" % (s["retransmits"], s["ticks"], s["wall_time_s"]))
    links = [l for l in s["radio"]["links"] if l["delivered"] or l["lost"]]
    # 8 x 8 robots 300 mm apart, range 500 mm: the 8 neighbours (diagonals 424 mm) of each
    want = 2 * (2 * 8 * 7 + 2 * 7 * 7)
    sent = s["ticks"] - 1                      # ticks 1..299 broadcast; the last is still in flight
    check(len(links) == want and all(l["delivered"] == sent - 1 and l["lost"] == 0 for l in links) and
          s["radio"]["overflow"] == 0 and s["radio"]["transmissions"] == 64 * sent,
          "radio: %d transmissions, %d links in range (of %d), each delivered %s times (want %d), overflow %d"
          % (s["radio"]["transmissions"], len(links), want, sorted(set(l["delivered"] for l in links)), sent - 1,
             s["radio"]["overflow"]))


def test_umbmark_fit():
    """UMBmark fit (tools/exp/calibrate.py) on worked numbers and on a robot with known errors"""
    from calibrate import umbmark_fit
    # worked: L = 2 m, b = 120 mm, x_cw = -100, x_ccw = -60 mm:
    # alpha = -160 / -8000 = 0.02 rad, beta = -40 / -8000 = 0.005 rad,
    # R = 1000 / sin(0.0025) = 400000.4 mm, E_d = (R + 60) / (R - 60) = 1.000300,
    # E_b = (pi/2) / (pi/2 - 0.02) = 1.012897, b = 121.548 mm
    f = umbmark_fit([(-100, 5)], [(-60, -5)], 2000, 120)
    check(abs(f["alpha"] - 0.02) < 1e-12 and abs(f["beta"] - 0.005) < 1e-12,
          "alpha %.6f, beta %.6f rad (worked: 0.02, 0.005)" % (f["alpha"], f["beta"]))
    check(abs(f["E_d"] - 1.000300) < 1e-6 and abs(f["E_b"] - 1.012897) < 1e-6 and abs(f["wheel_base_mm"] - 121.548) < 1e-3,
          "E_d %.6f, E_b %.6f, b %.3f mm (worked: 1.000300, 1.012897, 121.548)" % (f["E_d"], f["E_b"], f["wheel_base_mm"]))

    def square(turn, d_l, d_r, b_true, ratio, b_fw, side=2000.0, steps=400):
        """True end (x, y) of an ideal robot (wheel diameters d_l, d_r, base b_true) that drives
        the square by odometry with firmware diameter ratio `ratio` and wheel base b_fw."""
        g_l = 2 / (ratio + 1)
        g_r = 2 - g_l
        x = y = th = 0.0
        for _ in range(4):
            for dist_l, dist_r in ((side, side), (-turn * math.pi / 4 * b_fw, turn * math.pi / 4 * b_fw)):
                # odometric wheel travel -> wheel rotations -> true wheel travel (nominal diameter 60)
                sl, sr = dist_l / g_l / 60 * d_l / steps, dist_r / g_r / 60 * d_r / steps
                for _ in range(steps):
                    ds, dth = (sl + sr) / 2, (sr - sl) / b_true
                    x += ds * math.cos(th + dth / 2)
                    y += ds * math.sin(th + dth / 2)
                    th += dth
        return x, y
    # a robot with a 1.6 % larger right wheel and a 122 mm wheel base, fitted
    # round after round as tools/exp/calibrate.py does: the fit must find both
    ratio, base = 1.0, 120.0
    for _ in range(6):
        f = umbmark_fit([square(-1, 60.0, 60.96, 122.0, ratio, base)], [square(1, 60.0, 60.96, 122.0, ratio, base)],
                        2000, base)
        ratio, base = ratio * f["E_d"], f["wheel_base_mm"]
    # the firmware's mean wheel stays the nominal 60 mm while the true mean is
    # 60.48 mm, so its turns count 0.8 % short: the base that turns right is
    # 122 * 60 / 60.48 = 121.032 mm
    check(abs(ratio - 1.016) < 1e-4 and abs(base - 122.0 * 60 / 60.48) < 0.05,
          "known errors recovered: E_d %.5f (1.01600), wheel base %.3f mm (%.3f)" % (ratio, base, 122.0 * 60 / 60.48))


def test_calibrate_in_arena():
    """make calibrate: UMBmark squares in the arena find the encoders' scale ratio; bad input exits 2"""
    out = os.path.join(RUNS, "calibration-test", "calibration.yaml")
    if os.path.exists(out):
        os.remove(out)
    venv_py = os.path.join(ROOT, "build", "venv", "bin", "python")   # calibrate.py reads logs with PyPI lcm
    p = subprocess.run([venv_py, os.path.join(ROOT, "tools", "exp", "calibrate.py"), "--from", scn("calibrate"),
                        "--side-mm", "1000", "--runs", "2", "--rounds", "2", "--out", out],
                       capture_output=True, text=True, timeout=600)
    check(p.returncode == 0, "calibrate exits 0 (%d) %s" % (p.returncode, p.stderr.strip()[-300:]))
    m = re.search(r"^calibration: \{wheel_base_mm: ([\d.]+), wheel_diameter_ratio: ([\d.]+)\}$",
                  open(out).read() if os.path.exists(out) else "", re.M)
    check(m is not None, "writes a calibration line to %s" % os.path.relpath(out))
    if m:
        base, ratio = float(m.group(1)), float(m.group(2))
        # encoder_scale [1.01, 1.0]: the left wheel counts 1 % too many, so it is
        # effectively 1 % smaller: E_d = 1.01; turns count 0.5 % too far on average
        check(abs(ratio - 1.01) < 0.001, "E_d %.5f within 0.001 of the encoders' 1.01" % ratio)
        check(abs(base - 120 * 1.005) < 1.0, "wheel base %.2f mm within 1 mm of %.1f" % (base, 120 * 1.005))
    p = subprocess.run([venv_py, os.path.join(ROOT, "tools", "exp", "calibrate.py"), "--from", "/nonexistent.yaml"],
                       capture_output=True, text=True, timeout=60)
    check(p.returncode == 2 and "/nonexistent.yaml: cannot read the scenario" in p.stderr,
          "a missing scenario exits 2 naming it (%d: %s)" % (p.returncode, p.stderr.strip()))


def test_turn_error():
    """faults.turn_error_std_deg turns the robot at each turn, unseen by its encoders"""
    errs = {}
    for std in ("0", "3"):
        path = os.path.join(RUNS, "turn_error_%s.yaml" % std)
        with open(path, "w") as f:
            f.write(open(scn("turn_error")).read().replace("turn_error_std_deg: 3", "turn_error_std_deg: " + std))
        errs[std] = []
        for seed in [str(k) for k in range(1, 13)]:
            rc, _, err, _, s = run(path, "--seed", seed)
            check(rc == 0 and s is not None, "turn_error std %s seed %s exits 0 (%d) %s" % (std, seed, rc, err.strip()[-200:]))
            if s:
                errs[std].append(s["robots"][0]["odom_error_deg"])
    check(max(errs["0"] or [99]) < 0.3, "without turn error the heading estimate stays within 0.3 deg: %s"
          % ", ".join("%.2f" % e for e in errs["0"]))
    rms = math.sqrt(sum(e * e for e in errs["3"]) / max(1, len(errs["3"])))
    # the sum of 4 turns' N(0, 3 deg) is N(0, 6 deg); over 12 seeds the rms is
    # within [4.0, 7.9] deg with 90 % probability
    check(3.5 < rms < 10.0, "with N(0, 3 deg) at each of 4 turns the estimate is off by rms %.2f deg over 12 seeds "
          "(expected about 6; %s)" % (rms, ", ".join("%.2f" % e for e in errs["3"])))


def test_lf_arena():
    """Papers 001/004 in the arena: the follower's firmware keeps (900 mm, 270 deg) to the wandering leader
    from its radio states; deaf, it stands still; S004-2's l-psi and l-l reach the check values (kinematic
    engine); a bad leader_follower section is refused by file:line:field."""
    from exp_001 import arena_stats
    t1 = os.path.join(ROOT, "scenarios", "paper001_t1.yaml")
    rc, out, err, run_dir, s = run(t1, "--duration", "40")
    check(rc == 0 and s is not None, "paper001_t1 for 40 s exits 0 (%d) %s" % (rc, err.strip()[-300:]))
    if not s:
        return
    from lf_log import scenario_h_mm
    dl, dphi, the = arena_stats(os.path.join(run_dir, "bus.lcmlog"), 900, 270, scenario_h_mm(t1))
    check(dl < 20 and dphi < 2.0, "R2's true front point over 30-40 s: mean |dl| %.1f mm < 20, |dphi| %.2f deg < 2"
          % (dl, dphi))
    v = s["validator"]
    check(v["robot_robot_contacts"] == 0, "no robot-robot contact (%d), min separation %.0f mm"
          % (v["robot_robot_contacts"], v["min_separation_mm"]))
    lead = s["robots"][0]
    # SafeWander at 4 deg/s for 40 s: 160 deg of turn (true heading, not the log's firmware estimate)
    check(abs(lead["true_end"][2] - 160.0) < 5, "R1 wandered: true heading %.1f deg after 40 s (4 deg/s: 160)"
          % lead["true_end"][2])
    # copies of T1 beside a link to its robot models (robot_model: p3dx is read next to the file)
    copies = os.path.join(RUNS, "lf_arena")
    os.makedirs(copies, exist_ok=True)
    if not os.path.exists(os.path.join(copies, "models")):
        os.symlink(os.path.join(ROOT, "scenarios", "models"), os.path.join(copies, "models"))
    # the same follower out of the leader's radio range: it never hears it and stands still
    deaf = os.path.join(copies, "paper001_t1_deaf.yaml")
    with open(t1) as f, open(deaf, "w") as g:
        g.write(f.read().replace("range_mm: 20000", "range_mm: 100"))
    rc, out, err, run_dir, s = run(deaf, "--duration", "10")
    check(rc == 0 and s is not None, "deaf follower run exits 0 (%d)" % rc)
    if s:
        r2 = s["robots"][1]
        check(r2["end_error_mm"] < 5, "the deaf follower stood still: %.1f mm from its start" % r2["end_error_mm"])
    # paper 004's l-psi and l-l (S004-2) on the arena's kinematic engine: the check values within 1 %
    from exp_004 import CHECK, arena_final
    kin = os.path.join(copies, "paper004_s2_kinematic.yaml")
    with open(os.path.join(ROOT, "scenarios", "paper004_s2.yaml")) as f, open(kin, "w") as g:
        g.write(f.read().replace("tick_ms: 10\n", "tick_ms: 10\nphysics: {engine: kinematic}\n")
                .replace(", substep_ms: 2}", "}"))
    rc, out, err, run_dir, s = run(kin)
    check(rc == 0 and s is not None, "S004-2 on the kinematic engine exits 0 (%d) %s" % (rc, err.strip()[-200:]))
    if s:
        r = arena_final(os.path.join(run_dir, "bus.lcmlog"))
        far = {k: round(r[k], 2) for k, want in CHECK.items() if abs(r[k] - want) > 0.01 * want}
        check(not far, "S004-2 final L_12 %.1f, psi_12 %.2f deg, L_13 %.1f, L_23 %.1f mm within 1 %% of 1000, 135,"
              " 1000, 1200 (outside: %s)" % (r["L12_mm"], r["psi12_deg"], r["L13_mm"], r["L23_mm"], far or "none"))
    from it_lf import refused
    refused(os.path.join(copies, "paper001_t1_bad.yaml"), open(t1).read(), "followers: [{id: 2,", "followers: [{id: 5,",
            "leader_follower.followers[0]: 5 is not the id of a robot of the scenario")


TESTS = [test_square, test_log_readable, test_spy_decodes, test_straight_and_turn, test_determinism, test_process_layouts_agree, test_rfid_geometry,
         test_noise_determinism, test_bad_scenarios,
         test_robot_dies, test_garbage_messages, test_camera, test_camera_master,
         test_kinematic_arena, test_paper000_kinematic, test_p3dx_model]
TESTS += [test_radio_broadcast]   # the robots' radio broadcasts
TESTS += [test_lf_arena]   # paper 001's leader and follower in the arena
# every program's --help, export, replay, firmware rebuilds
TESTS += [test_help, test_export, test_replay, test_firmware_rebuilds, test_docs_stand_alone]
# the arena's world, validator, verdict, radio and input checks
TESTS += [test_obstacle_stop, test_push_object, test_head_on, test_radio, test_forged_done, test_bad_inputs,
          test_camera_obstacles, test_robots64]
# launcher, run isolation, the command center's input checks (issue 8, host side)
TESTS += [test_parallel_runs, test_launcher_flags, test_launcher_signals, test_forged_status, test_64_robots]
# UMBmark calibration and the turn error fault
TESTS += [test_umbmark_fit, test_calibrate_in_arena, test_turn_error]


def all_tests():
    """This file's TESTS, then each module it_*.py's TESTS (one module per area, so
    that work on different areas does not edit the same file)."""
    import importlib
    tests = list(TESTS)
    for path in sorted(glob.glob(os.path.join(HERE, "it_*.py"))):
        tests += importlib.import_module(os.path.basename(path)[:-3]).TESTS
    return tests


def main():
    tests = all_tests()
    if sys.argv[1:] in (["--help"], ["-h"]):
        print("usage: tests/integration/run_all.py [NAME ...]   (make integration)\n" + __doc__)
        print("tests: " + " ".join(t.__name__[5:] for t in tests))
        return
    os.makedirs(RUNS, exist_ok=True)
    names = sys.argv[1:]
    for t in tests:
        if names and t.__name__ not in names and t.__name__[5:] not in names:
            continue
        print("== %s: %s" % (t.__name__, t.__doc__.strip()))
        t0 = time.monotonic()
        t()
        print("   (%.1f s)" % (time.monotonic() - t0))
    if failures:
        print("\n%d integration check(s) failed:" % len(failures))
        for f in failures:
            print("  - " + f)
        sys.exit(1)
    print("\nall integration checks passed")


if __name__ == "__main__":
    main()

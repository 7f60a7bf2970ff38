"""Paper 003's Wi-Fi chain (docs/mqtt.md): the run's Mosquitto broker, the
command center's MQTT bridge (build/bin/mqtt-bridge) and the ESP8266 relay's
host build (build/bin/relay), all real: a real broker with its password file
and ACL, real LCM, the AVR images under simavr. A module of run_all.py."""
import json
import os
import re
import signal
import struct
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from itest import ROOT, RUNS, check, run, scn  # noqa: E402
import lcmlog  # noqa: E402
import broker as mqtt_broker  # noqa: E402  (tools/launch/broker.py)
import busauth  # noqa: E402  (tools/launch/busauth.py: the run's signatures)

sys.path.insert(0, os.path.join(ROOT, "build", "lcmtypes", "python"))
BIN = os.path.join(ROOT, "build", "bin")
CH_TASK, CH_STATUS = 0, 1   # frame channels: rows of proto/radio_table.h


def frame(ch, payload):
    """An AVR frame (proto/avr_frame.h) around payload."""
    c1 = c2 = 0
    for b in bytes([ch, len(payload)]) + payload:
        c1 = (c1 + b) & 0xFF
        c2 = (c2 + c1) & 0xFF
    return bytes([0xA5, ch, len(payload)]) + payload + bytes([c1, c2])


def status(robot_id, utime):
    from ftb import robot_status_t
    s = robot_status_t()
    s.utime, s.robot_id = utime, robot_id
    return s.encode()


def task(seq):
    from ftb import task_t
    t = task_t()
    t.utime, t.seq, t.kind, t.arg = 1000, seq, task_t.KIND_STRAIGHT, 100
    return t.encode()


def listening(pid):
    """The (address, port) of every listening TCP socket of process pid."""
    inodes = set()
    for fd in os.listdir("/proc/%d/fd" % pid):
        try:
            m = re.match(r"socket:\[(\d+)\]", os.readlink("/proc/%d/fd/%s" % (pid, fd)))
        except OSError:
            continue
        if m:
            inodes.add(m.group(1))
    out = []
    for table, v6 in (("/proc/net/tcp", False), ("/proc/net/tcp6", True)):
        with open(table) as f:
            for line in f.readlines()[1:]:
                x = line.split()
                if x[3] == "0A" and x[9] in inodes:   # LISTEN
                    addr, port = x[1].split(":")
                    if v6:
                        a = "::1" if addr == "0" * 24 + "01000000" else "::" if addr == "0" * 32 else addr
                    else:
                        a = ".".join(str(int(addr[i:i + 2], 16)) for i in (6, 4, 2, 0))
                    out.append((a, int(port, 16)))
    return out


class Chain:
    """A broker of its own (tools/launch/broker.py, as the launcher writes it) and helpers."""

    def __init__(self, name, ids):
        self.dir = os.path.join(RUNS, "%s-%d" % (name, os.getpid()))
        self.b = mqtt_broker.Broker(self.dir, 0x5EC, ids)
        self.proc = subprocess.Popen(self.b.argv(), stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
        self.b.watch(self.proc.stdout)   # its log: broker.log, the ACL's refusals counted in self.b.denied
        self.b.wait_ready(self.proc)
        self.pw = {u: open(p).read().split()[1] for u, p in self.b.cred.items()}

    def pub(self, topic, data, user=None, password=None, v5=False):
        argv = ["mosquitto_pub", "-h", "127.0.0.1", "-p", str(self.b.port), "-t", self.b.root + "/" + topic, "-s"]
        if user:
            argv += ["-u", user, "-P", password if password is not None else self.pw[user]]
        if v5:
            argv += ["-V", "mqttv5", "-q", "1"]
        p = subprocess.run(argv, input=data, capture_output=True, timeout=10)
        return p.returncode, p.stderr.decode(errors="replace").strip()

    def close(self):
        self.proc.terminate()
        self.proc.wait(5)


def stop(p):
    p.send_signal(signal.SIGTERM)
    try:
        _, err = p.communicate(timeout=5)
    except subprocess.TimeoutExpired:
        p.kill()
        _, err = p.communicate()
    return err.decode(errors="replace") if isinstance(err, bytes) else err


def test_mqtt_security():
    """Without the launcher, a broker as it writes it: no password or a wrong one refused; robot 2's login publishing on robot 1's status topic refused by the ACL and nothing on STATUS_R01; garbage, oversized, wrong-robot and broken frames counted and dropped by the bridge and by the relay, which go on carrying good frames byte for byte; the relay cuts its motor line within 1 s of the bridge falling silent; the broker listens on 127.0.0.1 only."""
    c = Chain("mqtt-security", [1, 2])
    procs = []
    try:
        socks = listening(c.proc.pid)
        check(socks == [("127.0.0.1", c.b.port)], "the broker's listening sockets: %s (want only 127.0.0.1:%d)"
              % (socks, c.b.port))
        good = frame(CH_STATUS, status(1, 1000))
        rc, err = c.pub("R01/status", good)
        check(rc != 0 and "not authorised" in err, "no password: refused (exit %d, '%s')" % (rc, err.splitlines()[:1]))
        rc, err = c.pub("R01/status", good, "r01", "wrong")
        check(rc != 0 and "not authorised" in err, "wrong password: refused (exit %d, '%s')" % (rc, err.splitlines()[:1]))

        port = 7000 + os.getpid() % 2000
        url = "udpm://239.255.%d.%d:%d?ttl=0" % (os.getpid() % 250, (os.getpid() // 250) % 250 + 1, port)
        log = os.path.join(c.dir, "bus.lcmlog")
        logger = subprocess.Popen(["lcm-logger", "-q", "-f", "--lcm-url=" + url, log], stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL)
        procs.append(logger)
        counts = os.path.join(c.dir, "counts.json")
        bridge = subprocess.Popen([os.path.join(BIN, "mqtt-bridge"), "--ids", "1,2", "--root", c.b.root, "--cred",
                                   c.b.cred["bridge"], "--port", str(c.b.port), "--lcm", url, "--counts", counts],
                                  stderr=subprocess.PIPE)
        procs.append(bridge)
        master, slave = os.openpty()
        os.set_blocking(master, False)
        fifo = os.path.join(c.dir, "R01.motor")
        os.mkfifo(fifo)
        line = os.open(fifo, os.O_RDWR | os.O_NONBLOCK)
        relay = subprocess.Popen([os.path.join(BIN, "relay"), "--id", "1", "--device", os.ttyname(slave), "--root",
                                  c.b.root, "--cred", c.b.cred["r01"], "--port", str(c.b.port), "--motor-line", fifo],
                                 stderr=subprocess.PIPE)
        procs.append(relay)
        time.sleep(1.5)

        # up: what reaches the bus as robot 1
        rc, err = c.pub("R01/status", frame(CH_STATUS, status(1, 777000)), "r02", v5=True)
        check("Not authorized" in err, "r02 publishing on R01/status: the ACL refuses it ('%s')" % err)
        # robot 2's login on its own topic, a status that says robot 1: the bridge's check
        c.pub("R02/status", frame(CH_STATUS, status(1, 888000)), "r02")
        bad_up = [b"hello", b"\xa5" * 5000, frame(CH_STATUS, status(2, 2000)), good[:-1] + bytes([good[-1] ^ 1]),
                  frame(CH_TASK, task(0)), good + b"\x00"]
        for data in bad_up:
            c.pub("R01/status", data, "r01")
        c.pub("R01/status", frame(CH_STATUS, status(1, 5000)), "r01")
        # down: garbage, oversized, a status on the task topic, then a good task
        for data in (b"\x00" * 3, b"\xa5" * 5000, good, frame(CH_TASK, task(0))[:-2]):
            c.pub("R01/task", data, "bridge")
        want = frame(CH_TASK, task(7))
        c.pub("R01/task", want, "bridge")
        # the AVR's side of the UART: noise, a good status, robot 2's status, a broken one
        os.write(master, b"\x01\x02\x03" + frame(CH_STATUS, status(1, 6000)) + frame(CH_STATUS, status(2, 6100))
                 + frame(CH_STATUS, status(1, 6200))[:-1] + b"\x00")
        time.sleep(1.0)
        got = b""
        try:
            got = os.read(master, 4096)
        except BlockingIOError:
            pass
        check(got == want, "the relay wrote the one good task frame to the UART, byte for byte (%d bytes: %s)"
              % (len(got), got.hex()[:40]))
        check(bridge.poll() is None and relay.poll() is None, "bridge and relay still running after the bad input")
        level = os.read(line, 64)
        t_cut = time.monotonic()
        err_bridge = stop(bridge)
        cut_after = None
        while time.monotonic() - t_cut < 3:
            try:
                b = os.read(line, 64)
            except BlockingIOError:
                b = b""
            if b.endswith(b"0"):
                cut_after = time.monotonic() - t_cut
                break
            time.sleep(0.01)
        check(level.endswith(b"1") and cut_after is not None and 0.25 <= cut_after <= 1.0,
              "motor line up while the bridge beats (%r), cut %s s after the bridge stopped (want 0.5 s, at most 1)"
              % (level, "%.2f" % cut_after if cut_after is not None else "never"))
        err_relay = stop(relay)
        m = re.search(r"(\d+) frames up, (\d+) down, (\d+) bad from the UART, (\d+) bad from the broker", err_relay)
        check(m is not None and m.group(1) == "1" and m.group(2) == "1" and int(m.group(3)) >= 2
              and m.group(4) == "4", "the relay's account: %s (want 1 up, 1 down, >= 2 bad from the UART, 4 bad from "
              "the broker)" % (m.group(0) if m else err_relay.strip().splitlines()[-1:]))
        with open(counts) as f:
            n = json.load(f)["topics"]
        check(n["R01/status"] == {"messages": 2, "bad": len(bad_up)} and n["R02/status"] == {"messages": 0, "bad": 1},
              "the bridge's counts: R01/status %s (want 2 through, %d bad), R02/status %s (want 0 through, 1 bad: "
              "robot 1's status on robot 2's topic)" % (n["R01/status"], len(bad_up), n["R02/status"]))
        check(c.b.denied == {"r02": {"R01/status": 1}},
              "the broker's log read: publishes the ACL refused %s (want r02's one on R01/status)" % c.b.denied)
        logger.send_signal(signal.SIGINT)
        logger.wait(5)
        st = [m.msg for m in lcmlog.messages(log, ["STATUS_R01", "STATUS_R02"])]
        seen = sorted((s.robot_id, s.utime) for s in st)
        check(seen == [(1, 5000), (1, 6000)], "on the bus: %s (want R01's two good statuses; nothing of r02's or the "
              "bad ones)" % seen)
        check("reconnected" not in err_bridge, "the bridge's stderr: %s" % err_bridge.strip().splitlines()[:2])
    finally:
        for p in procs:
            if p.poll() is None:
                p.kill()
                p.wait()
        c.close()


def test_mqtt_square():
    """mqtt_square.yaml at real time: R01 and R02 on their ATmega16 images, each UART behind a relay, through the broker and the bridge: both end within 20 mm / 2 deg, every status through the chain (10 a second), the bridge's per-topic counts in summary.json, the broker on 127.0.0.1, nothing of the run left running."""
    rc, out, err, run_dir, s = run(scn("mqtt_square"), "--speed", "1", timeout=300)
    check(rc == 0 and s is not None and s["result"] == "ok",
          "mqtt_square: exit %d, %s %s" % (rc, s and s["end_reason"], err.strip()[-400:] if rc else ""))
    if not s:
        return
    for rid in (1, 2):
        r = [x for x in s["robots"] if x["id"] == rid][0]
        check(r["end_error_mm"] is not None and r["end_error_mm"] <= 20 and abs(r["end_error_deg"]) <= 2,
              "R%02d ends %.1f mm / %.2f deg from its commanded pose (at most 20 mm / 2 deg)"
              % (rid, r["end_error_mm"] or -1, r["end_error_deg"] or -1))
        n = len(list(lcmlog.messages(os.path.join(run_dir, "bus.lcmlog"), ["STATUS_R%02d" % rid])))
        t = s.get("mqtt", {}).get("topics", {})
        want = int(s["sim_time_s"] * 10)
        check(n >= want - 3 and t.get("R%02d/status" % rid) == {"messages": n, "bad": 0},
              "R%02d: %d statuses on the bus in %.1f s (want %d), the bridge counted %s" % (
                  rid, n, s["sim_time_s"], want, t.get("R%02d/status" % rid)))
        check(t.get("R%02d/task" % rid, {}).get("messages", 0) >= 4 and t.get("R%02d/heartbeat" % rid, {}).get(
              "messages", 0) >= 2 * int(s["wall_time_s"]) - 2, "R%02d: %s tasks down, %s relay heartbeats"
              % (rid, t.get("R%02d/task" % rid), t.get("R%02d/heartbeat" % rid)))
    with open(os.path.join(run_dir, "mqtt", "mosquitto.conf")) as f:
        listener = [l for l in f if l.startswith("listener")]
    check(len(listener) == 1 and listener[0].split()[2] == "127.0.0.1",
          "the broker's one listener: %s" % listener)
    left = subprocess.run(["pgrep", "-f", run_dir], capture_output=True, text=True).stdout.split()
    check(not left, "no process of the run left: %s" % left)


def launch(args, until):
    """Start the launcher on mqtt_square; call until(run_dir, t) every 50 ms until it returns True;
    then wait for the run's end. (exit code, stdout, stderr, run_dir, summary)"""
    p = subprocess.Popen([sys.executable, os.path.join(ROOT, "tools", "launch", "run.py"), scn("mqtt_square"),
                          "--speed", "1", "--quiet", "--no-plots", "--runs-dir", RUNS] + args,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    run_dir, t0 = None, time.monotonic()
    while p.poll() is None and time.monotonic() - t0 < 120:
        if run_dir is None:
            stamp = sorted(d for d in os.listdir(RUNS) if d.endswith("-mqtt_square"))
            cand = os.path.join(RUNS, stamp[-1]) if stamp else None
            if cand and os.path.exists(os.path.join(cand, "launcher.pid")):
                with open(os.path.join(cand, "launcher.pid")) as f:
                    if f.read().strip() == str(p.pid):
                        run_dir = cand
        if run_dir and until(run_dir, time.monotonic() - t0):
            break
        time.sleep(0.05)
    out, err = p.communicate(timeout=120)
    s = None
    if run_dir and os.path.exists(os.path.join(run_dir, "summary.json")):
        with open(os.path.join(run_dir, "summary.json")) as f:
            s = json.load(f)
    return p.returncode, out, err, run_dir, s


def robot_moves(run_dir, rid):
    """(utime of each tick, R<rid>'s true position) from the run's log."""
    idx, out = None, []
    for m in lcmlog.messages(os.path.join(run_dir, "bus.lcmlog"), ["SIM_TICK"]):
        t = m.msg
        if t.tick < 0:
            continue
        ids = [r.robot_id for r in t.robots]
        if rid in ids:
            tr = t.truth[ids.index(rid)]
            out.append((t.utime, tr.x_mm, tr.y_mm))
    return out


def test_mqtt_broker_killed():
    """The broker SIGKILLed 4 s into mqtt_square: both AVR robots stop (the relays cut the wheels after 0.5 s of silence) within 1 s of the chain going dark; the run fails naming the broker, exit 1; no process of the run is left."""
    killed = {}

    def kill_broker(run_dir, t):
        if "t0" not in killed and os.path.exists(os.path.join(run_dir, "bus.url")):
            killed["t0"] = t    # the run's processes start
        if t - killed.get("t0", t) < 4.0:
            return False
        conf = os.path.join(run_dir, "mqtt", "mosquitto.conf")
        pids = subprocess.run(["pgrep", "-f", conf], capture_output=True, text=True).stdout.split()
        for pid in pids:
            os.kill(int(pid), signal.SIGKILL)
        killed["pids"] = pids
        return True
    rc, out, err, run_dir, s = launch([], kill_broker)
    check(len(killed.get("pids", [])) == 1, "one broker process killed: %s" % killed.get("pids"))
    check(rc == 1 and re.search(r"run failed: mqtt-broker \(pid \d+\) was killed by signal 9 \(SIGKILL\): the MQTT "
                                r"broker is gone", err) is not None,
          "exit %d, '%s'" % (rc, [l for l in err.splitlines() if "run failed" in l]))
    check(s is not None and "mqtt-broker" in (s.get("end_reason") or ""), "summary.json: %s" % (s and s.get("end_reason")))
    if not run_dir:
        return
    # when the chain went dark (the last status through it, in the run's time), and when each robot last moved
    log = os.path.join(run_dir, "bus.lcmlog")
    ev = [(ts, ch) for _, ts, ch, _ in lcmlog.events(log)]
    tick_ts = [ts for ts, ch in ev if ch == "SIM_TICK"]
    for rid in (1, 2):
        ticks = robot_moves(run_dir, rid)
        last_up = max(ts for ts, ch in ev if ch == "STATUS_R%02d" % rid)
        k = next(i for i, ts in enumerate(tick_ts) if ts >= last_up)
        t_dark = ticks[min(k, len(ticks) - 1)][0]
        moving = [b[0] for a, b in zip(ticks, ticks[1:]) if abs(b[1] - a[1]) + abs(b[2] - a[2]) > 0.05]
        stop_s = (moving[-1] - t_dark) * 1e-6 if moving else None
        still_s = (ticks[-1][0] - moving[-1]) * 1e-6 if moving else None
        check(stop_s is not None and stop_s <= 1.0 and still_s >= 0.1,
              "R%02d: the chain dark at %.2f s of the run (its last status), the robot's last motion %.2f s later "
              "(at most 1 s), then still for %.2f s to the run's end" % (
                  rid, (t_dark - ticks[0][0]) * 1e-6, stop_s if stop_s is not None else -1, still_s or -1))
        with open(os.path.join(run_dir, "stderr.txt")) as f:
            cut = [l for l in f if l.startswith("relay R%02d: motor line cut" % rid)]
        check(len(cut) == 1, "R%02d's relay: %s" % (rid, cut))
    left = subprocess.run(["pgrep", "-f", run_dir], capture_output=True, text=True).stdout.split()
    check(not left, "no process of the run left: %s" % left)


def test_mqtt_forged_status():
    """A forger with robot 2's credentials (the run's r02.cred) during mqtt_square: robot 1's status on R01/status is refused by the broker's ACL (MQTT 5: Not authorized) and counted (summary.json mqtt.acl_denied, a line on stderr); robot 1's status on R02/status is counted bad by the bridge; neither reaches LCM, where every status is signed with the run's key as the robot it carries; the run ends ok."""
    forged = {}

    def forge(run_dir, t):
        cred = os.path.join(run_dir, "mqtt", "r02.cred")
        conf = os.path.join(run_dir, "mqtt", "mosquitto.conf")
        log = os.path.join(run_dir, "mqtt", "broker.log")
        if "up" not in forged:   # the bridge and R02's relay logged in: the chain carries statuses
            text = open(log, errors="replace").read() if os.path.exists(log) else ""
            if " as cc-bridge " in text and " as R02 " in text:
                forged["up"] = t
            return False
        if t - forged["up"] < 2.0:
            return False
        user, pw = open(cred).read().split()[:2]
        port = [l.split()[1] for l in open(conf) if l.startswith("listener")][0]
        root = mqtt_broker.topic_root(int(open(os.path.join(run_dir, "run.id")).read()))
        for topic, utime in (("R01/status", 777000), ("R02/status", 888000)):
            p = subprocess.run(["mosquitto_pub", "-h", "127.0.0.1", "-p", port, "-t", root + "/" + topic, "-s",
                                "-u", user, "-P", pw, "-V", "mqttv5", "-q", "1"],
                               input=frame(CH_STATUS, status(1, utime)), capture_output=True, timeout=10)
            forged[topic] = p.stderr.decode(errors="replace").strip()
        return True
    rc, out, err, run_dir, s = launch([], forge)
    check(rc == 0 and s is not None and s["result"] == "ok", "mqtt_square with the forger: exit %d, %s"
          % (rc, s and s["end_reason"]))
    check("Not authorized" in forged.get("R01/status", "") and forged.get("R02/status") == "",
          "r02 on R01/status refused by the ACL ('%s'); on its own R02/status taken by the broker ('%s')"
          % (forged.get("R01/status"), forged.get("R02/status")))
    m = (s or {}).get("mqtt", {})
    check(m.get("acl_denied") == {"r02": {"R01/status": 1}} and
          "mqtt-broker: refused a publish by login r02 on R01/status: not in its ACL" in err,
          "counted: summary.json mqtt.acl_denied %s, and said on stderr" % m.get("acl_denied"))
    check(m.get("topics", {}).get("R02/status", {}).get("bad") == 1,
          "the bridge counted robot 1's status on R02/status bad: %s" % m.get("topics", {}).get("R02/status"))
    if not run_dir:
        return
    v = busauth.Verifier(busauth.read_key(run_dir), s["run_id"])
    senders, bad, forged_seen = {}, 0, []
    for _, ts, ch, data in lcmlog.events(os.path.join(run_dir, "bus.lcmlog")):
        if not ch.startswith("STATUS_R"):
            continue
        try:
            payload, sender, seq = v.check(ch, data)
        except busauth.BadMessage:
            bad += 1
            continue
        senders[ch] = senders.get(ch, set()) | {sender}
        msg = lcmlog.decode(payload)
        if msg is not None and msg.utime in (777000, 888000):
            forged_seen.append((ch, msg.utime))
    check(not forged_seen and bad == 0 and {"STATUS_R01", "STATUS_R02"} <= set(senders) and
          all(v == {k[-3:]} for k, v in senders.items()),
          "on LCM: every status signed with the run's key as its robot (%s, %d not), none of the forged ones (%s)"
          % (senders, bad, forged_seen))


def test_mqtt_broker_restart():
    """--broker-restart 4,0.3: the broker stopped 4 s into mqtt_square and started again 0.3 s later; the bridge and both relays reconnect and say the gap; the run ends ok with every task done."""
    rc, out, err, run_dir, s = run(scn("mqtt_square"), "--speed", "1", "--broker-restart", "4,0.3", timeout=300)
    check(rc == 0 and s is not None and s["result"] == "ok",
          "exit %d, %s %s" % (rc, s and s["end_reason"], err.strip()[-400:] if rc else ""))
    gaps = re.findall(r"(mqtt-bridge|relay R0\d): reconnected to the broker after a gap of ([\d.]+) s", err)
    check(sorted(g[0] for g in gaps) == ["mqtt-bridge", "relay R01", "relay R02"]
          and all(0.2 <= float(g[1]) <= 1.0 for g in gaps), "reconnected, with the gap: %s" % gaps)
    m = (s or {}).get("mqtt", {})
    check(m.get("broker_gaps") == 1 and 0.2 <= m.get("broker_gap_worst_s", 0) <= 1.0,
          "summary.json mqtt: %s gap(s), worst %s s" % (m.get("broker_gaps"), m.get("broker_gap_worst_s")))


def test_mqtt_bad_input():
    """relay and mqtt-bridge refuse bad arguments naming them (exit 2); a scenario on link: mqtt refuses --speed max (exit 2, before any folder)."""
    cases = [
        ([os.path.join(BIN, "relay"), "--id", "1"], 2, "--id, --device, --root and --cred are required"),
        ([os.path.join(BIN, "relay"), "--id", "120", "--device", "/dev/null", "--root", "ftb/x", "--cred", "/dev/null"],
         2, "--id 1..99"),
        ([os.path.join(BIN, "mqtt-bridge"), "--ids", "1,x", "--root", "ftb/x", "--cred", "/dev/null"], 2,
         "--ids: robot numbers 1..99"),
        ([os.path.join(BIN, "mqtt-bridge"), "--ids", "1", "--root", "ftb/#", "--cred", "/dev/null"], 2,
         "no MQTT wildcards"),
        ([os.path.join(BIN, "mqtt-bridge"), "--ids", "1", "--root", "ftb/x", "--cred", "/dev/null", "--port", "99999"],
         2, "--port 1..65535: got '99999'"),
        ([os.path.join(BIN, "relay"), "--id", "1", "--bogus", "x"], 2, "unknown option '--bogus'"),
        ([os.path.join(BIN, "relay"), "--id", "1", "--port"], 2, "--port: its value is missing"),
        ([sys.executable, os.path.join(ROOT, "tools", "launch", "run.py"), scn("mqtt_square"), "--speed", "max"], 2,
         "robots on link: mqtt run on the wall clock"),
    ]
    for argv, code, msg in cases:
        p = subprocess.run(argv, capture_output=True, text=True, timeout=30)
        check(p.returncode == code and msg in p.stderr, "%s %s: exit %d (want %d), '%s'" % (
            os.path.basename(argv[1] if argv[0] == sys.executable else argv[0]), " ".join(argv[-2:]), p.returncode,
            code, p.stderr.strip().splitlines()[0] if p.stderr.strip() else ""))


TESTS = [test_mqtt_security, test_mqtt_square, test_mqtt_broker_killed, test_mqtt_forged_status,
         test_mqtt_broker_restart, test_mqtt_bad_input]

if __name__ == "__main__":
    print("usage: it_mqtt is a module of tests/integration/run_all.py: "
          "run_all.py mqtt_security mqtt_square mqtt_broker_killed mqtt_forged_status mqtt_broker_restart mqtt_bad_input")

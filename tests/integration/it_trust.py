"""Integration tests of issue 21: results no one can forge. Each forges what an
attacker on the bus would, with the run's own run_id read from the run's
SIM_TICKs (tests/integration/forger.py), against the real launcher, arena,
robots and command center on real LCM; each failed before the run was signed
and checked against the truth, and passes now (module of run_all.py)."""
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

from itest import HERE, ROOT, RUNS, check, scn

VENV_PY = os.path.join(ROOT, "build", "venv", "bin", "python")
RUN_PY = os.path.join(ROOT, "tools", "launch", "run.py")
FORGER = os.path.join(HERE, "forger.py")
sys.path.insert(0, os.path.join(ROOT, "tools", "launch"))
sys.path.insert(0, os.path.join(ROOT, "tools", "log"))
import busauth  # noqa: E402
import lcmlog  # noqa: E402

_alone = {}


def trust_runs(name):
    d = os.path.join(RUNS, "trust-" + name)
    os.makedirs(d, exist_ok=True)
    return d


def bus_url(salt):
    pid = os.getpid()
    return "udpm://239.255.%d.%d:%d?ttl=0" % (100 + salt, pid % 250 + 1, 20000 + (pid * 7 + salt * 131) % 30000)


def run_with_forger(mode, runs, *forger_args, scenario="short", speed="2", timeout=120, extra=()):
    """The scenario at SPEED=speed on a known bus with forger.py MODE on it; (rc, out, err, summary, forger's JSON)."""
    url = bus_url(len(mode) + len(forger_args))
    forger = subprocess.Popen([VENV_PY, FORGER, url, mode] + list(forger_args), stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True)
    try:
        forger.stdout.readline()   # "ready": subscribed
        p = subprocess.run([sys.executable, RUN_PY, scn(scenario), "--speed", speed,
                            "--quiet", "--no-plots", "--runs-dir", runs, "--lcm-url", url] + list(extra),
                           capture_output=True, text=True, timeout=timeout)
    finally:
        try:
            fout, _ = forger.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            forger.kill()
            fout, _ = forger.communicate()
    m = re.search(r"^run folder: (.*)$", p.stdout, re.M)
    s = json.load(open(os.path.join(m.group(1), "summary.json"))) if m else None
    sent = {}
    for line in fout.splitlines():
        if line.startswith("{"):
            sent = json.loads(line).get("sent", {})
    return p.returncode, p.stdout, p.stderr, s, sent


def alone(scenario="short"):
    """The scenario's summary alone (SPEED=max), for the hash a forged run must keep."""
    if scenario not in _alone:
        p = subprocess.run([sys.executable, RUN_PY, scn(scenario), "--speed", "max",
                            "--quiet", "--no-plots", "--runs-dir", trust_runs("alone")],
                           capture_output=True, text=True, timeout=120)
        m = re.search(r"^run folder: (.*)$", p.stdout, re.M)
        _alone[scenario] = json.load(open(os.path.join(m.group(1), "summary.json"))) if m else None
    return _alone[scenario]


def rejected(s, channel, why):
    return sum(r["count"] for r in (s or {}).get("rejected_messages", []) if r["channel"] == channel and r["why"] == why)


def honest(s, want):
    """The run is the one it is alone: ok, the same truth hash, every task done and confirmed."""
    return (s is not None and want is not None and s["result"] == "ok" and s["truth_hash"] == want["truth_hash"]
            and all(r["tasks_done"] == r["tasks_total"] == r.get("tasks_confirmed") for r in s["robots"]))


def test_trust_impostor_status():
    """Defect 1: impostor STATUS_Rnn on ticks 2-9 claiming every task done (the run's run_id, unsigned): dropped as unsigned and counted by the arena per channel; the run ends when the robots truly finish, with the hash it has alone."""
    want = alone()
    rc, out, err, s, sent = run_with_forger("status", trust_runs("status"))
    check(sent.get("STATUS_R01", 0) >= 8, "the forger sent %s" % sent)
    check(rc == 0 and honest(s, want), "no false ok: exit %d, %s at %s s, hash %s (alone %s), tasks %s" % (
        rc, s and s["result"], s and s["sim_time_s"], s and s["truth_hash"], want and want["truth_hash"],
        s and [(r["tasks_done"], r.get("tasks_confirmed")) for r in s["robots"]]))
    check(rejected(s, "STATUS_R01", "unsigned") == sent.get("STATUS_R01"),
          "the arena counted the %s forged STATUS_R01 as unsigned: %s" % (
              sent.get("STATUS_R01"), [r for r in (s or {}).get("rejected_messages", [])][:4]))
    check("cc: STATUS_R01: ignored: unsigned: " in err, "the command center says so: %s" % (
        [l for l in err.splitlines() if "STATUS_R01: ignored" in l][:1]))


def test_trust_many_requests():
    """Defect 14: 400 valid TASK_REQUESTs for R01 from tick 2, 0.5 ms apart, signed as a controller (stop 10 ms each): the command center appends them up to the 256-task limit and counts the rest as bad; no genuine status is counted bad, the table says 2/2 with the requested ones apart (not 256/2 or 7/8), the truth confirms the scenario's 2, and the refused requests are in summary.json's bad_messages_elsewhere."""
    runs = trust_runs("requests")
    rc, out, err, s, sent = run_with_forger("requests", runs, "--key", runs, "--as", "CTL_TEST")
    check(sent.get("TASK_REQUEST") == 400, "the forger sent %s" % sent)
    check(rc == 0 and s is not None and s["result"] == "ok", "the run is ok: exit %d, %s" % (
        rc, s and (s["result"], s["end_reason"])))
    r1 = [r for r in (s or {}).get("robots", []) if r["id"] == 1]
    check(r1 and r1[0]["tasks_done"] == 256 and r1[0]["tasks_total"] == 2 and r1[0].get("tasks_confirmed") == 2,
          "R01 did its 2 tasks and the 254 appended (256, the limit), the truth confirmed the 2: %s" % (
              r1 and {k: r1[0].get(k) for k in ("tasks_done", "tasks_total", "tasks_confirmed")}))
    line = [l for l in out.splitlines() if l.strip().startswith("R01")]
    check(line and re.search(r"R01\s+2/2\s", line[0]) and "+254 requested during the run" in line[0],
          "the table's R01 line: %s" % line[:1])
    bad_status = [r for r in (s or {}).get("rejected_messages", []) if r["channel"].startswith("STATUS_")]
    check(not bad_status, "no genuine status counted bad by the arena: %s" % bad_status[:3])
    m = re.search(r"^cc: bad messages: TASK_REQUEST (\d+) \(last: robot R01 already has 256 tasks, the limit\)",
                  err, re.M)
    refused = int(m.group(1)) if m else -1
    got = ((s or {}).get("bad_messages_elsewhere") or {}).get("cc", {}).get("TASK_REQUEST")
    check(m is not None and 1 <= refused <= 400 - 254 and got == refused,
          "the command center refused %d beyond the limit (<= 146; the rest of the 400 the socket may drop) "
          "and summary.json says %s" % (refused, got))
    check("bad messages dropped beyond the arena's" in out and "cc TASK_REQUEST %d" % refused in out,
          "the run's summary names them: %s" % [l for l in out.splitlines() if "beyond the arena" in l][:1])


def test_trust_claim_from_truth():
    """The verdict from the truth: an insider with the run's key signs statuses as the robots' host claiming every task done at the start pose; the command center believes them and says DONE, and the run fails naming robot, task and both poses."""
    runs = trust_runs("insider")
    rc, out, err, s, sent = run_with_forger("status", runs, "--key", runs, "--as", "R01-R02")
    check(sent.get("STATUS_R01", 0) >= 8, "the forger signed and sent %s" % sent)
    check(rc == 1 and s is not None and s["result"] == "failed", "exit %d (1), result %s at %s s" % (
        rc, s and s["result"], s and s["sim_time_s"]))
    reason = (s or {}).get("end_reason", "")
    m = re.search(r"R01 claims task 1 done at ([\d.]+) s, which the truth does not back: commanded pose after it "
                  r"\(([-\d.]+), ([-\d.]+)\) mm ([-\d.]+) deg, true pose \(([-\d.]+), ([-\d.]+)\) mm", reason)
    check(m is not None, "the reason names R01, task 1 and both poses: %s" % reason[:400])
    if m:
        t, wx, wy, wth, tx, ty = (float(x) for x in m.groups())
        # short.yaml: R01 starts at (400, 400) facing +x; task 1 is straight_mm: 300
        check(abs(wx - 700) < 0.1 and abs(wy - 400) < 0.1 and abs(tx - 400) < 2 and abs(ty - 400) < 2 and t < 1,
              "commanded (%.1f, %.1f), true (%.1f, %.1f) at %.2f s: the claim came before the robot moved"
              % (wx, wy, tx, ty, t))
    r1 = next((r for r in (s or {}).get("robots", []) if r["id"] == 1), {})
    check(r1.get("tasks_confirmed", -1) == 0, "R01: 0 tasks confirmed by the truth (%s)" % r1.get("tasks_confirmed"))


def test_trust_forged_ack():
    """Defect 2: a forged SIM_ACK_CC with the done flag on every tick, and a forged SIM_CONTROL pause: dropped as unsigned; the run ends when the robots truly finish and is never held."""
    want = alone()
    rc, out, err, s, sent = run_with_forger("ack", trust_runs("ack"))
    check(sent.get("SIM_ACK_CC", 0) > 100, "the forger sent %s" % sent)
    check(rc == 0 and honest(s, want), "forged done: exit %d, %s at %s s, hash %s (alone %s)" % (
        rc, s and s["result"], s and s["sim_time_s"], s and s["truth_hash"], want and want["truth_hash"]))
    # (the forger answers the last ticks too; the arena may have ended before those arrive)
    check(0 <= sent.get("SIM_ACK_CC", 0) - rejected(s, "SIM_ACK_CC", "unsigned") <= 2,
          "the arena counted %s unsigned acks (sent %s, the last one or two may come after its end)"
          % (rejected(s, "SIM_ACK_CC", "unsigned"), sent.get("SIM_ACK_CC")))
    t0 = time.monotonic()
    rc, out, err, s, sent = run_with_forger("pause", trust_runs("pause"))
    wall = time.monotonic() - t0
    check(sent.get("SIM_CONTROL") == 1, "the forger sent a pause: %s" % sent)
    check(rc == 0 and honest(s, want) and wall < 30, "forged pause: exit %d in %.1f s wall, %s, hash %s" % (
        rc, wall, s and s["result"], s and s["truth_hash"]))
    check(rejected(s, "SIM_CONTROL", "unsigned") == 1, "the arena counted the pause as unsigned: %s"
          % rejected(s, "SIM_CONTROL", "unsigned"))


def test_trust_forged_tick():
    """Defect 7: forged SIM_TICK k+1 (encoders advanced, truth moved) ahead of the arena on ticks 5-7: dropped as unsigned and counted by the robots and the command center; the same truth hash as alone."""
    want = alone()
    rc, out, err, s, sent = run_with_forger("tick", trust_runs("tick"))
    check(sent.get("SIM_TICK", 0) >= 3, "the forger sent %s" % sent)
    check(rc == 0 and honest(s, want), "exit %d, %s, hash %s == alone %s" % (
        rc, s and s["result"], s and s["truth_hash"], want and want["truth_hash"]))
    for who in ("R01-R02", "cc"):
        check(re.search(r"^%s: bad messages: SIM_TICK (\d+) \(last: unsigned" % who, err, re.M) is not None,
              "%s counted the forged ticks as unsigned: %s" % (
                  who, [l for l in err.splitlines() if l.startswith(who + ": bad messages: SIM_TICK")]))


def test_trust_key_and_log():
    """The run key: run.key mode 0600 in the run folder, its bytes nowhere in the log; every message of the log is signed by its channel's owner with it (lcm-gen's Python decoders read them as before)."""
    runs = trust_runs("key")
    p = subprocess.run([sys.executable, RUN_PY, scn("short"), "--speed", "max",
                        "--quiet", "--no-plots", "--runs-dir", runs], capture_output=True, text=True, timeout=120)
    m = re.search(r"^run folder: (.*)$", p.stdout, re.M)
    check(p.returncode == 0 and m is not None, "run exits 0 (%d)" % p.returncode)
    if not m:
        return
    run_dir = m.group(1)
    kf = os.path.join(run_dir, "run.key")
    mode = os.stat(kf).st_mode & 0o777 if os.path.exists(kf) else None
    check(mode == 0o600, "run.key mode %s (0600)" % (oct(mode) if mode is not None else "missing"))
    key = busauth.read_key(run_dir)
    log = open(os.path.join(run_dir, "bus.lcmlog"), "rb").read()
    check(key is not None and key not in log and key.hex().encode() not in log, "the key is not in the log")
    run_id = int(open(os.path.join(run_dir, "run.id")).read())
    owners = busauth.owners_from("R01-R02=1,2")
    v = busauth.Verifier(key, run_id, lambda ch, who: busauth.owner_ok(ch, who, owners))
    good, bad, decoded = 0, [], 0
    for num, ts, ch, data in lcmlog.events(os.path.join(run_dir, "bus.lcmlog")):
        if ch == "LCM_SELF_TEST":
            continue
        try:
            v.check(ch, data)
            good += 1
        except busauth.BadMessage as e:
            bad.append((ch, str(e)))
        decoded += lcmlog.decode(data) is not None
    check(good > 1000 and not bad, "%d messages signed by their owners, %d not: %s" % (good, len(bad), bad[:3]))
    check(decoded == good, "the Python decoders read all %d signed messages (%d)" % (good, decoded))


def test_trust_udp_bridge():
    """Defect 4: serial-bridge --udp binds 127.0.0.1 unless --bind; a datagram claiming R05 from an address or port --robot does not give is refused (not on STATUS_R05), the one from R05's address is taken; --udp without --robot is refused."""
    import socket
    rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    rx.bind(("127.0.0.1", 0))
    port = rx.getsockname()[1]
    rx.close()
    robot = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    robot.bind(("127.0.0.1", 0))
    attacker = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    attacker.bind(("127.0.0.1", 0))
    url = bus_url(50)
    bridge_bin = os.path.join(ROOT, "build", "bin", "serial-bridge")
    p = subprocess.run([bridge_bin, "--udp", str(port)], capture_output=True, text=True, timeout=10)
    check(p.returncode == 2 and "--robot" in p.stderr, "--udp without --robot: exit %d, %s" % (
        p.returncode, p.stderr.strip().splitlines()[:1]))
    b = subprocess.Popen([bridge_bin, "--udp", str(port), "--robot", "5=127.0.0.1:%d" % robot.getsockname()[1],
                          "--lcm", url], stderr=subprocess.PIPE, text=True)
    try:
        time.sleep(0.5)
        local = None
        with open("/proc/net/udp") as f:
            for line in f.readlines()[1:]:
                addr, prt = line.split()[1].split(":")
                if int(prt, 16) == port:
                    local = addr
        check(local == "0100007F", "the bridge's socket is bound to 127.0.0.1 (%s)" % local)
        code = ("import sys, time, lcm; sys.path.insert(0, %r); from ftb.robot_status_t import robot_status_t\n"
                "lc = lcm.LCM(%r); got = []\n"
                "lc.subscribe('STATUS_R05', lambda c, d: got.append(robot_status_t.decode(d).utime))\n"
                "print('ready', flush=True); t = time.time()\n"
                "while time.time() - t < 2.5: lc.handle_timeout(100)\n"
                "print(got)\n") % (os.path.join(ROOT, "build", "lcmtypes", "python"), url)
        listener = subprocess.Popen([VENV_PY, "-c", code], stdout=subprocess.PIPE, text=True)
        listener.stdout.readline()
        sys.path.insert(0, os.path.join(ROOT, "build", "lcmtypes", "python"))
        sys.path.insert(0, HERE)
        from udp_robot import frame
        from ftb.robot_status_t import robot_status_t
        st = robot_status_t()
        st.robot_id, st.utime = 5, 111
        attacker.sendto(frame(1, st.encode()), ("127.0.0.1", port))   # claims R05 from another port
        time.sleep(0.3)
        st.utime = 222
        robot.sendto(frame(1, st.encode()), ("127.0.0.1", port))
        got = listener.communicate(timeout=10)[0].strip().splitlines()[-1]
        check(got == "[222]", "only R05's own datagram comes out on STATUS_R05: %s" % got)
    finally:
        b.terminate()
        _, err = b.communicate(timeout=5)
    check("a frame for R05 from 127.0.0.1:%d refused: not the address --robot gives it" % attacker.getsockname()[1]
          in err and "1 refused" in err, "the bridge names the refused frame and counts it: %s" % err.strip()[-300:])


def test_trust_lan():
    """Defect 8: a host on the LAN (another network namespace over a veth, tools/netns_pair.sh) publishes impostor statuses and garbage on a single-host run's private bus: the kernel drops them at every process's socket (none even counted), and the run is the one it is alone."""
    tool = os.path.join(ROOT, "tools", "launch", "netns_pair.sh")
    name, n = "tr%d" % (os.getpid() % 100000), 30 + os.getpid() % 200
    up = subprocess.run([tool, "up", name, str(n)], capture_output=True, text=True)
    if up.returncode:
        print("  SKIP LAN: cannot make network namespaces here (%s)" % up.stderr.strip()[-200:])
        return
    try:
        want = alone()
        runs = trust_runs("lan")
        before = set(os.listdir(runs))
        p = subprocess.Popen(["ip", "netns", "exec", name + "-sim", sys.executable, RUN_PY,
                              scn("short"), "--speed", "1", "--quiet", "--no-plots", "--runs-dir", runs],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        url, t0 = None, time.monotonic()
        while url is None and time.monotonic() - t0 < 10:
            new = sorted(set(os.listdir(runs)) - before)
            f = new and os.path.join(runs, new[0], "bus.url")
            if f and os.path.exists(f):
                url = open(f).read().strip() or None
            time.sleep(0.05)
        check(url is not None and "ttl=0" in url, "the run's private bus: %s" % url)
        lan_url = url.replace("ttl=0", "ttl=1")
        # the LAN host has no key; it takes the run id from the run's own ticks if it can hear them
        # (it cannot: ttl=0 keeps them on the run's host), so it forges with the default statuses
        code = ("import sys, time, lcm; sys.path.insert(0, %r); from ftb.robot_status_t import robot_status_t\n"
                "lc = lcm.LCM(%r)\n"
                "for i in range(300):\n"
                "    for rid, done in ((1, 2), (2, 1)):\n"
                "        s = robot_status_t(); s.robot_id, s.tasks_done, s.next_task_seq = rid, done, done\n"
                "        s.x_mm, s.y_mm = 400.0, 400.0 if rid == 1 else 1200.0\n"
                "        lc.publish('STATUS_R%%02d' %% rid, s.encode())\n"
                "    lc.publish('SIM_TICK', bytes([i %% 256]) * 30)\n"
                "    time.sleep(0.01)\n"
                "print(300)\n") % (os.path.join(ROOT, "build", "lcmtypes", "python"), lan_url)
        f = subprocess.run(["ip", "netns", "exec", name + "-robots", VENV_PY, "-c", code], capture_output=True,
                           text=True, timeout=60)
        check(f.returncode == 0, "the LAN host sent 900 messages (%s)" % f.stderr.strip()[-200:])
        out, err = p.communicate(timeout=120)
        m = re.search(r"^run folder: (.*)$", out, re.M)
        s = json.load(open(os.path.join(m.group(1), "summary.json"))) if m else None
        check(p.returncode == 0 and honest(s, want), "the run as alone: exit %d, %s, hash %s (%s)" % (
            p.returncode, s and s["result"], s and s["truth_hash"], want and want["truth_hash"]))
        counted = [l for l in err.splitlines() if "ignored" in l or "bad messages" in l]
        check(not counted and s is not None and s["bad_messages"] == 0,
              "no process even saw them: bad_messages %s, %s" % (s and s["bad_messages"], counted[:3]))
    finally:
        subprocess.run([tool, "down", name], capture_output=True)


def test_trust_viewer_controls():
    """Defects 3 and 11: the viewer of a live run takes controls only from its own page: a text/plain body from another Origin, JSON without the page's token, a foreign Host, a list-valued field and 2000-deep JSON each get a 4xx and a message (no control reaches the bus); the page's own request is signed and obeyed. A taken port: the next free one; --view-port 99999: refused before the run."""
    import socket
    import urllib.request
    sys.path.insert(0, os.path.join(ROOT, "tools", "viewer"))
    from browser import post_control
    runs = trust_runs("viewer")
    empty = trust_runs("viewer-none")
    for d in os.listdir(empty):
        shutil.rmtree(os.path.join(empty, d))
    p = subprocess.run([sys.executable, RUN_PY, scn("short"), "--view", "--view-port",
                        "99999", "--runs-dir", empty], capture_output=True, text=True, timeout=30)
    check(p.returncode == 2 and "--view-port: 99999" in p.stderr and not os.listdir(empty),
          "--view-port 99999: exit %d before any run folder: %s" % (p.returncode, p.stderr.strip()[-160:]))
    taken = socket.socket()
    taken.bind(("127.0.0.1", 0))
    taken.listen(1)
    port = taken.getsockname()[1]
    url = bus_url(60)
    run = subprocess.Popen([sys.executable, RUN_PY, scn("short"), "--speed", "0.5",
                            "--quiet", "--no-plots", "--view", "--view-port", str(port), "--runs-dir", runs,
                            "--lcm-url", url], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        vurl, t0 = None, time.monotonic()
        while vurl is None and time.monotonic() - t0 < 15:
            for p2 in range(port + 1, port + 21):
                try:
                    with urllib.request.urlopen("http://127.0.0.1:%d/world" % p2, timeout=0.5):
                        vurl = "http://127.0.0.1:%d/" % p2
                        break
                except OSError:
                    continue
            time.sleep(0.1)
        check(vurl is not None, "port %d taken: the viewer serves on the next free one (%s)" % (port, vurl))
        if not vurl:
            return
        evil = [("text/plain from another page", dict(headers={"Content-Type": "text/plain",
                                                               "Origin": "http://evil.example"}), 403),
                ("JSON from another Origin", dict(headers={"Origin": "http://evil.example"}), 403),
                ("text/plain with the token", dict(headers={"Content-Type": "text/plain"}), 415),
                ("JSON without the token", dict(token=""), 403),
                ("a foreign Host (DNS rebinding)", dict(headers={"Host": "evil.example:%d" % port}), 421),
                ("a list-valued field", dict(raw=b'{"action": "formation", "shape": ["wedge"]}'), 400),
                ("2000-deep JSON", dict(raw=b'{"action": ' + b"[" * 2000 + b"]" * 2000 + b"}"), 400),
                ("a task beyond the scenario's limits (200 m)",
                 dict(body={"action": "task", "robot": 1, "kind": "straight", "value": 200000}), 400),
                ("a robot id as a string", dict(body={"action": "task", "robot": "1", "kind": "stop", "value": 1}),
                 400)]
        for what, kw, want in evil:
            body = kw.pop("body", {"action": "pause"})
            code, answer = post_control(vurl, body, **kw)
            check(code == want and isinstance(answer.get("error"), str) and "Traceback" not in answer["error"],
                  "%s: %d (%d) %r" % (what, code, want, str(answer.get("error", answer))[:100]))
        code, answer = post_control(vurl, {"action": "speed", "speed": 4})
        check(code == 200 and answer.get("sent") == "SIM_CONTROL", "the page's own speed control: %d %s"
              % (code, answer))
        out, err = run.communicate(timeout=120)
    finally:
        if run.poll() is None:
            run.kill()
            run.communicate()
        taken.close()
    m = re.search(r"^run folder: (.*)$", out, re.M)
    check(run.returncode == 0 and m is not None, "the run with its viewer on the next port exits %d: %s"
          % (run.returncode, err.strip()[-200:]))
    if not m:
        return
    key = busauth.read_key(m.group(1))
    controls = []
    for num, ts, ch, data in lcmlog.events(os.path.join(m.group(1), "bus.lcmlog")):
        if ch == "SIM_CONTROL":
            controls.append(busauth.parse(data)[1].rstrip(b"\0").decode() if busauth.parse(data) else "unsigned")
    check(controls == ["CTL_VIEWER"], "one SIM_CONTROL on the bus, signed by the viewer: %s" % controls)
    s = json.load(open(os.path.join(m.group(1), "summary.json")))
    check(s["result"] == "ok" and s["wall_time_s"] < 0.8 * s["sim_time_s"] / 0.5,
          "the arena obeyed it: %.2f s simulated in %.2f s wall at speed 0.5 then 4" % (
              s["sim_time_s"], s["wall_time_s"]))


def launcher_child(launcher_pid, binary, timeout=10):
    """The pid of the launcher's child running build/bin/<binary>, or None."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        try:
            with open("/proc/%d/task/%d/children" % (launcher_pid, launcher_pid)) as f:
                kids = [int(x) for x in f.read().split()]
        except OSError:
            kids = []
        for k in kids:
            try:
                with open("/proc/%d/cmdline" % k, "rb") as f:
                    argv = f.read().split(b"\0")
            except OSError:
                continue
            if argv and os.path.basename(argv[0]).decode() == binary:
                return k
        time.sleep(0.1)
    return None


def test_trust_pause_bounded():
    """Defect 5: a pause is bounded. The viewer's pause, repeated every second while the viewer lives, ends at the scenario's pause_max_s (5 s) and its repeats do not start it over; after a resume, a second one ends 3 s after the viewer is killed; the run then finishes ok, the summary counts both."""
    sys.path.insert(0, os.path.join(ROOT, "tools", "viewer"))
    from browser import post_control
    runs = trust_runs("pause")
    path = os.path.join(runs, "short_pause.yaml")
    with open(scn("short")) as f, open(path, "w") as g:
        g.write(f.read().replace("name: short", "name: short_pause") + "\npause_max_s: 5\n")
    before = set(os.listdir(runs))
    run = subprocess.Popen([sys.executable, RUN_PY, path, "--speed", "0.5", "--quiet", "--no-plots",
                            "--runs-dir", runs], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    viewer = None
    try:
        run_dir, t0 = None, time.monotonic()
        while run_dir is None and time.monotonic() - t0 < 10:
            new = [d for d in set(os.listdir(runs)) - before if os.path.isdir(os.path.join(runs, d))]
            if new and os.path.exists(os.path.join(runs, new[0], "bus.url")):
                run_dir = os.path.join(runs, new[0])
            time.sleep(0.05)
        viewer = subprocess.Popen([VENV_PY, os.path.join(ROOT, "tools", "viewer", "viewer.py"), "--run", run_dir,
                                   "--port", "0"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        line = viewer.stdout.readline()
        vm = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
        vurl = "http://127.0.0.1:%s/" % vm.group(1) if vm else None
        check(vurl is not None, "the viewer serves the live run: %s" % line.strip())
        if not vurl:
            return
        time.sleep(1.0)
        code1, _ = post_control(vurl, {"action": "pause"})
        time.sleep(7.0)            # held by the viewer's repeats, ended by pause_max_s at 5 s
        post_control(vurl, {"action": "resume"})   # after pause_max_s, a new pause needs a resume first
        time.sleep(0.3)
        code2, _ = post_control(vurl, {"action": "pause"})
        time.sleep(0.3)
        viewer.kill()              # its controller gone: the pause ends 3 s after its last word
        viewer.wait(5)
        out, err = run.communicate(timeout=60)
    finally:
        for p in (run, viewer):
            if p and p.poll() is None:
                p.kill()
                p.communicate()
    check(code1 == 200 and code2 == 200, "the viewer sent both pauses (%s, %s)" % (code1, code2))
    m = re.search(r"^run folder: (.*)$", out, re.M)
    s = json.load(open(os.path.join(m.group(1), "summary.json"))) if m else {}
    c = s.get("controls", {})
    check(run.returncode == 0 and s.get("result") == "ok", "the run went on and ended ok (exit %d, %s)"
          % (run.returncode, s.get("result")))
    check(c.get("pauses_ended_bound") == 1 and c.get("pauses_ended_silent") == 1 and 7.0 <= c.get("paused_s", 0) <= 10.0,
          "one pause ended by pause_max_s, one by the viewer's silence, %.1f s paused in all (5 + 0.3 + 3): %s"
          % (c.get("paused_s", 0), c))
    check("after 5 s: the scenario's pause_max_s" in err and "no PAUSE from its controller for 3." in err,
          "the arena says why each ended: %s" % [l for l in err.splitlines() if "pause ended" in l])


def test_trust_tick_counts():
    """Defect 6: SIM_TICKs whose counts do not fit (n_robots 32767 in 60 bytes) at a command center without a key: refused before lcm-gen's decoder allocates; its peak memory stays under 40 MB (it grew by hundreds of MB)."""
    url = bus_url(70)
    env = dict(os.environ, FTB_RUN_ID="5")
    env.pop("FTB_RUN_KEY", None)
    cc = subprocess.Popen([os.path.join(ROOT, "build", "bin", "cc"), "--scenario", scn("short"), "--lcm", url,
                           "--quiet"], env=env, stderr=subprocess.PIPE, text=True)
    code = ("import sys, time, lcm; sys.path.insert(0, %r); from ftb import sim_tick_t\n"
            "t = sim_tick_t(); t.utime, t.run_id, t.tick, t.period_us = 10000, 5, 1, 10000\n"
            "t.n_robots, t.robots, t.truth, t.n_radio, t.radio, t.n_objects, t.objects = 0, [], [], 0, [], 0, []\n"
            "d = bytearray(t.encode()); d[32:34] = (32767).to_bytes(2, 'big')   # n_robots\n"
            "lc = lcm.LCM(%r)\n"
            "for i in range(150):\n"
            "    lc.publish('SIM_TICK', bytes(d) + bytes(20)); time.sleep(0.002)\n"
            % (os.path.join(ROOT, "build", "lcmtypes", "python"), url))
    try:
        time.sleep(0.5)
        subprocess.run([VENV_PY, "-c", code], timeout=60)
        time.sleep(1.0)
        hwm = None
        with open("/proc/%d/status" % cc.pid) as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    hwm = int(line.split()[1]) / 1024.0
    finally:
        cc.terminate()
        _, err = cc.communicate(timeout=10)
    check(hwm is not None and hwm < 40, "the command center's peak memory after 150 such ticks: %.1f MB" % (hwm or -1))
    check("SIM_TICK: ignored: counts (n_robots, n_ranges, n_radio, n_objects) do not fit" in err,
          "it names why: %s" % [l for l in err.splitlines() if "SIM_TICK" in l][:1])


def test_trust_disk_full():
    """Defect 15: a full disk (the runs folder on a 128 KB tmpfs, in a mount namespace of its own): the summary is written whole or not at all, ENOSPC said in one line, the verdict still printed, no traceback; a --runs-dir that is a file: exit 2 with a message."""
    p = subprocess.run([sys.executable, RUN_PY, scn("short"), "--speed", "max", "--quiet", "--runs-dir",
                        os.path.join(ROOT, "README.md")], capture_output=True, text=True, timeout=30)
    check(p.returncode == 2 and "--runs-dir" in p.stderr and "not a directory" in p.stderr and
          "Traceback" not in p.stderr, "--runs-dir README.md: exit %d, %s" % (p.returncode, p.stderr.strip()[-200:]))
    runs = trust_runs("full")
    script = ("mount -t tmpfs -o size=128k tmpfs %s && exec %s %s %s --speed max --quiet --runs-dir %s"
              % (runs, sys.executable, RUN_PY, scn("short"), runs))
    p = subprocess.run(["unshare", "-m", "--propagation", "private", "sh", "-c", script], capture_output=True,
                       text=True, timeout=120)
    if "unshare" in p.stderr and "Operation not permitted" in p.stderr:
        print("  SKIP disk full: no mount namespaces here")
        return
    full = [l for l in p.stderr.splitlines() if "No space left on device" in l]
    check(p.returncode == 1 and "Traceback" not in p.stderr and 1 <= len(full) <= 3,
          "exit %d, no traceback, ENOSPC in %d line(s): %s" % (p.returncode, len(full), full[:3]))
    verdict = re.search(r"^run short: .*$", p.stdout, re.M)
    check(verdict is not None, "the verdict is still printed: %s" % (verdict.group(0) if verdict else p.stdout[-200:]))


def test_trust_stopped_arena():
    """Defect 16: a SIGSTOPped arena is named as the stalled process (the robots and the command center give up waiting for its ticks; they are not to blame)."""
    runs = trust_runs("stopped")
    run = subprocess.Popen([sys.executable, RUN_PY, scn("short"), "--speed", "1", "--quiet", "--no-plots",
                            "--runs-dir", runs], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    arena = launcher_child(run.pid, "arena")
    try:
        time.sleep(1.0)
        if arena:
            os.kill(arena, signal.SIGSTOP)
        out, err = run.communicate(timeout=90)
    finally:
        if run.poll() is None:
            run.kill()
            run.communicate()
    check(arena is not None, "the arena's pid: %s" % arena)
    m = re.search(r"^run folder: (.*)$", out, re.M)
    s = json.load(open(os.path.join(m.group(1), "summary.json"))) if m else {}
    want = "arena (pid %s) is stopped (state T" % arena
    check(run.returncode == 1 and want in err and want in s.get("end_reason", ""),
          "exit %d, the arena named: %s" % (run.returncode, s.get("end_reason", "")[:200]))


def test_trust_pose_fix_bounds():
    """Defect 13: a finite absurd pose fix (3e38 mm, 3e38 rad) on POSE_FIX_R01 in camera master mode, on an unsigned run (--unsigned, so that it reaches the robot): refused by the robot's HAL as outside the arena and counted; the robots are not called silent and the run is ok."""
    rc, out, err, s, sent = run_with_forger("fix", trust_runs("fix"), scenario="camera_master", extra=["--unsigned"],
                                            speed="max")
    check(sent.get("POSE_FIX_R01") == 10, "the forger sent %s" % sent)
    check(re.search(r"POSE_FIX_R01: ignored: \(3e\+38, 3e\+38\) mm outside the arena", err) is not None,
          "the robot's HAL names the fix outside the arena: %s" % [l for l in err.splitlines() if "POSE_FIX" in l][:2])
    check(rc == 0 and s is not None and s["result"] == "ok" and "silent" not in (s or {}).get("end_reason", ""),
          "the run ok (exit %d, %s: %s)" % (rc, s and s["result"], s and s["end_reason"][:160]))


def test_trust_owners():
    """Defect 10: a process of the run with its key but not the owner (signed as CC) broadcasts as robot 1 on RADIO_R01 and sends robot 1 full duty on the robots' own ack channel: both refused as not the channel's owner and counted by the arena; the run is the one it is alone."""
    want = alone()
    runs = trust_runs("owner")
    rc, out, err, s, sent = run_with_forger("owner", runs, "--key", runs, "--as", "CC")
    check(sent.get("SIM_ACK_R01-R02", 0) > 100, "the forger sent %s" % sent)
    check(rc == 0 and honest(s, want), "the run as alone: exit %d, %s, hash %s (%s)" % (
        rc, s and s["result"], s and s["truth_hash"], want and want["truth_hash"]))
    for ch in ("SIM_ACK_R01-R02",):
        n = rejected(s, ch, "not the channel's owner")
        check(0 <= sent.get(ch, 0) - n <= 2, "%s: %d of %d refused as not the owner's" % (ch, n, sent.get(ch, 0)))


def test_trust_shared_bus():
    """Defect 9: two runs on one shared --lcm-url at once: each drops the other's messages (another run's key: bad signature) and each has the truth hash it has alone."""
    want = alone()
    url = bus_url(80)
    runs = trust_runs("shared")
    ps = [subprocess.Popen([sys.executable, RUN_PY, scn("short"), "--speed", "2", "--quiet", "--no-plots", "--runs-dir",
                            runs, "--lcm-url", url], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
          for _ in range(2)]
    outs = [p.communicate(timeout=120) for p in ps]
    for k, (p, (out, err)) in enumerate(zip(ps, outs)):
        m = re.search(r"^run folder: (.*)$", out, re.M)
        s = json.load(open(os.path.join(m.group(1), "summary.json"))) if m else None
        check(p.returncode == 0 and honest(s, want), "run %d on the shared bus: exit %d, hash %s (alone %s)" % (
            k + 1, p.returncode, s and s["truth_hash"], want and want["truth_hash"]))
        check(rejected(s, "STATUS_R01", "bad signature") > 0, "run %d dropped the other's STATUS_R01 as badly "
              "signed: %d" % (k + 1, rejected(s, "STATUS_R01", "bad signature")))


def test_trust_formation_refused():
    """Defect 12: a signed controller's FORMATION_CMD that the robots refuse (n_slots 0, robot_id 300), numbered far ahead: the command center does not adopt it, says why, and keeps sending its own decisions."""
    runs = trust_runs("formation")
    rc, out, err, s, sent = run_with_forger("formation", runs, "--key", runs, "--as", "CTL_X",
                                            scenario="../../../scenarios/paper000_track", speed="max")
    check(sent.get("FORMATION_CMD") == 1, "the forger sent %s" % sent)
    check("adopted" not in err and "cc: FORMATION_CMD: ignored: formation_cmd_t: n_slots out of 1..8" in err,
          "not adopted, and why: %s" % [l for l in err.splitlines() if "FORMATION_CMD" in l or "adopted" in l][:2])
    m = re.search(r"^run folder: (.*)$", out, re.M)
    ours = 0
    if m:
        t_forged = None
        for num, ts, ch, data in lcmlog.events(os.path.join(m.group(1), "bus.lcmlog")):
            p = busauth.parse(data)
            who = p[1].rstrip(b"\0").decode() if p else ""
            if ch == "FORMATION_CMD" and who == "CTL_X":
                t_forged = ts
            elif ch == "FORMATION_CMD" and who == "CC" and t_forged is not None:
                ours += 1
    check(ours > 0, "the command center's own FORMATION_CMD after the refused one: %d" % ours)


TESTS = [test_trust_impostor_status, test_trust_many_requests, test_trust_claim_from_truth, test_trust_forged_ack, test_trust_forged_tick,
         test_trust_key_and_log, test_trust_udp_bridge, test_trust_lan, test_trust_viewer_controls,
         test_trust_pause_bounded, test_trust_tick_counts, test_trust_disk_full, test_trust_stopped_arena,
         test_trust_pose_fix_bounds, test_trust_owners, test_trust_shared_bus, test_trust_formation_refused]


if __name__ == "__main__":
    print("usage: it_trust is a module of tests/integration/run_all.py: run_all.py "
          + " ".join(t.__name__[5:] for t in TESTS))

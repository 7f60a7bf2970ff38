"""Paper 000 (issue 10) in the arena: the followers run coord_step() in their firmware, the target
broadcasts its pose on the radio, the followers decide the formation switches themselves and tell one
another on the radio (switch.by robots, the paper), or the command center decides them (switch.by
command_center, ours), and a user can switch it by hand (build/bin/formation-cmd)."""
import math
import os
import re
import subprocess
import time

from itest import ROOT, HERE, RUNS, check, run, scn  # noqa: F401

import exp_000

TRACK = os.path.join(ROOT, "scenarios", "paper000_track.yaml")
FORMATION_CMD = os.path.join(ROOT, "build", "bin", "formation-cmd")
ROAD_WALLS = ((0, 1250, 1700, 1900), (1750, 3000, 1700, 1900))   # W1, W2 of S000-1: x0, x1, y0, y1 [mm]


def wall_mm(x, y):
    """Distance [mm] from (x, y) to the nearer of S000-1's walls."""
    return min(math.hypot(max(x0 - x, 0, x - x1), max(y0 - y, 0, y - y1)) for x0, x1, y0, y1 in ROAD_WALLS)


def radio(log):
    """[(t_ms, from, kind, formation, arg, peer_id)] of the followers' radio messages, in time order."""
    import lcmlog
    return sorted((m.utime // 1000, m.from_id, m.kind, m.formation, m.arg, m.peer_id) for _, _, m in
                  lcmlog.messages(log, {"RADIO_R%02d" % i for i in exp_000.FOLLOWERS}))


def estimates(log, rid):
    """[(t_ms, x_mm, y_mm)] of robot rid's reported estimates (its statuses)."""
    import lcmlog
    return [(m.utime // 1000, m.x_mm, m.y_mm) for _, _, m in lcmlog.messages(log, {"STATUS_R%02d" % rid})]


def check_told(log, t_s, shape, by):
    """A robot's decision at t_s: every other follower relays it (KIND_FORMATION naming the decider) within
    100 ms and broadcasts the shape from 200 ms after it on. The relay times."""
    t_ms, kind = round(t_s * 1000), {"column": 2, "wedge": 3}[shape]
    msgs = radio(log)
    decider = int(by[1:])
    for rid in exp_000.FOLLOWERS:
        if rid == decider:
            continue
        relay = [m[0] for m in msgs if m[1] == rid and m[2] == exp_000.lcm_types()[1].KIND_FORMATION and m[3] == kind
                 and m[5] == decider]
        states = [m[3] for m in msgs if m[1] == rid and m[2] == 1 and m[0] >= t_ms + 200]
        check(relay and t_ms <= relay[0] <= t_ms + 100 and states and all(f == kind for f in states[:50]),
              "R%d takes R%d's %s at %d ms: relays it at %s ms, then broadcasts %s in %d of its next %d states"
              % (rid, decider, shape, t_ms, relay[0] if relay else "never", shape,
                 sum(f == kind for f in states[:50]), len(states[:50])))


def test_paper000_arena():
    """S000-1 seed 1, the paper's laws: the line forms; the switch to column is decided by the robot near the road, on its own estimate, and told to the others on the radio; the wedge only once the last slot's estimate is below 1750 mm; same seed, same truth."""
    rc, out, err, run_dir, s = run(TRACK, "--seed", "1")
    check(s is not None and rc in (0, 1) and s["end_reason"].startswith("duration reached"),
          "S000-1 runs its 70 s (exit %d) %s" % (rc, err.strip()[-300:]))
    if not s:
        return
    log = os.path.join(run_dir, "bus.lcmlog")
    target = next(r for r in s["robots"] if r["id"] == 1)
    check(target["tasks_done"] == 7 and target["end_error_mm"] <= 30,
          "the target drives its 7 legs and ends within 30 mm of (180, 5) cm: %d, %.1f mm"
          % (target["tasks_done"], target["end_error_mm"]))
    sw = exp_000.switches(log)
    check(sw and sw[0][1] == "column" and 10.0 <= sw[0][0] <= 16.0 and sw[0][2] != "cc",
          "line -> column between 10 and 16 s, decided by a robot (not the command center): %s" % sw)
    if not sw or sw[0][2] == "cc":
        return
    decider = int(sw[0][2][1:])
    t_ms = round(sw[0][0] * 1000)
    after = [e for e in estimates(log, decider) if e[0] >= t_ms][:1]
    before = [e for e in estimates(log, decider) if e[0] < t_ms - 100][-1:]
    check(after and wall_mm(after[0][1], after[0][2]) < 300 + 13 and before
          and wall_mm(before[0][1], before[0][2]) >= 300,
          "R%d decided it on its own estimate: %.0f mm from a wall at its status after (< 300 mm + 100 ms at "
          "v_max), %.0f mm 100 ms before (>= 300)" % (decider, after and wall_mm(*after[0][1:]) or -1,
                                                      before and wall_mm(*before[0][1:]) or -1))
    check_told(log, sw[0][0], "column", sw[0][2])
    import lcmlog
    cmds = sorted({m.seq for _, _, m in lcmlog.messages(log, {"FORMATION_CMD"})})
    check(cmds == [1], "the command center sent only the start (FORMATION_CMD seqs %s)" % cmds)
    # the wedge: R5 (the column's last slot) decides it once its estimate is below 1750 mm, and only then
    low = [e for e in estimates(log, 5) if e[0] > t_ms and e[2] < 1750]
    wedge = [x for x in sw if x[1] == "wedge"]
    if low:
        check(wedge and wedge[0][2] == "R5" and low[0][0] - 100 <= wedge[0][0] * 1000 <= low[0][0],
              "R5's estimate below 1750 mm from %d ms: it decides the wedge within the status period before: %s"
              % (low[0][0], wedge))
    else:
        check(not wedge, "R5's estimate never below 1750 mm in the column (it does not pass the road in this "
                         "seed with the paper's laws): no wedge (%s)" % wedge)
    rows = exp_000.arena_rows(log)
    for rid in exp_000.FOLLOWERS:
        err_at = {r["t_ms"]: exp_000.slot_error_mm(r) for r in rows[rid] if r["formation"] == 1}
        best = min(e for t, e in err_at.items() if 3000 <= t <= 9500)
        check(best < 80 and err_at.get(9500, 1e9) < 120,
              "R%d forms the line: within 80 mm of its slot before the target's first turn (closest %.0f mm), "
              "within 120 mm at 9.5 s (%.0f mm)" % (rid, best, err_at.get(9500, -1)))
        events = sum(r["event"] for r in rows[rid])
        check(25 <= events <= 90, "R%d coordinates (A6: every 10 cm, at tags) %d times in 70 s" % (rid, events))
    v = s["validator"]
    check(v["contacts_recorded"] and isinstance(v["min_separation_mm"], float),
          "the validator records contacts and the minimum separation: %d robot-robot, %d robot-obstacle, "
          "min separation %.1f mm (the paper's laws; the experiment reports these)"
          % (v["robot_robot_contacts"], v["robot_obstacle_contacts"], v["min_separation_mm"]))
    rc2, _, _, _, s2 = run(TRACK, "--seed", "1")
    check(s2 is not None and s2["truth_hash"] == s["truth_hash"],
          "same seed, same truth hash: %s, %s" % (s["truth_hash"], s2 and s2["truth_hash"]))


def test_paper000_central():
    """switch.by command_center (ours, labelled): the command center decides the column on the reported estimates and sends it on FORMATION_CMD; no robot decides."""
    path = os.path.join(RUNS, "paper000_central.yaml")
    with open(path, "w") as f:
        f.write(exp_000.variant(open(TRACK).read(), {"switch_by": "command_center"}))
    rc, out, err, run_dir, s = run(path, "--seed", "1", "--duration", "20")
    check(s is not None and rc in (0, 1), "it runs 20 s (exit %d) %s" % (rc, err.strip()[-300:]))
    if not s:
        return
    log = os.path.join(run_dir, "bus.lcmlog")
    sw = exp_000.switches(log, path)
    check(len(sw) == 1 and sw[0][1] == "column" and sw[0][2] == "cc" and 10.0 <= sw[0][0] <= 16.0
          and re.search(r"cc: t=[0-9.]+ s: formation column \(command 2\)", err),
          "line -> column between 10 and 16 s, decided by the command center (its stderr says so): %s" % sw)
    told = [m for m in radio(log) if m[2] == exp_000.lcm_types()[1].KIND_FORMATION]
    check(not told, "no robot decides or relays a formation: %d KIND_FORMATION messages" % len(told))


def test_paper000_ours():
    """S000-1 seed 1 with our tracking law and the column on the target's trail: no contact, both switches, R2 on its slot more often than with the paper's laws."""
    path = os.path.join(RUNS, "paper000_ours.yaml")
    with open(path, "w") as f:
        f.write(exp_000.variant(open(TRACK).read(), dict(exp_000.ARENA_LINES[-1][1])))
    rc, out, err, run_dir, s = run(path, "--seed", "1")
    check(rc == 0 and s is not None and s["result"] == "ok",
          "it runs its 70 s with the validator's verdict ok, exit 0 (%d) %s" % (rc, err.strip()[-300:]))
    if not s:
        return
    v = s["validator"]
    check(v["robot_robot_contacts"] + v["robot_obstacle_contacts"] + v["robot_wall_contacts"] == 0,
          "no contact (robot-robot %d, robot-obstacle %d, wall %d); min separation of the footprint discs %.1f mm"
          % (v["robot_robot_contacts"], v["robot_obstacle_contacts"], v["robot_wall_contacts"],
             v["min_separation_mm"]))
    log = os.path.join(run_dir, "bus.lcmlog")
    sw = exp_000.switches(log)
    check([f for _, f, _ in sw] == ["column", "wedge"] and sw[0][2] != "cc" and sw[1][2] == "R5",
          "line -> column (decided by a robot) -> wedge (decided by R5, the column's last): %s" % sw)
    for t_s, shape, by in sw[:2]:
        if by != "cc":
            check_told(log, t_s, shape, by)
    rows = exp_000.arena_rows(log, scenario=path)
    r2 = exp_000.shares(rows[2], exp_000.formed_ms(rows))["event"][0]   # from the formation's first forming
    import sys
    p = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "exp", "exp_000.py"), "arena", "--seeds", "0"],
                       capture_output=True, text=True, timeout=60)
    check(p.returncode != 0 and "--seeds" in p.stderr and "must be >= 1" in p.stderr,
          "exp_000 arena --seeds 0: refused, naming --seeds (%d: %s)" % (p.returncode, p.stderr.strip()[:100]))
    check(r2 >= 44.0, "R2 within 8 cm of its slot at >= 44 %% of its coordination events from the formation's first "
                      "forming (the paper's laws on seed 1: 39.3 %%, make exp-000): %.1f %%" % r2)


def test_paper000_by_hand():
    """A formation switch by hand during a run: formation-cmd sends wedge; the followers take it and broadcast it; the command center adopts it."""
    p = subprocess.run([FORMATION_CMD, "--help"], capture_output=True, text=True, timeout=10)
    check(p.returncode == 0 and p.stdout.startswith("usage: formation-cmd"), "formation-cmd --help exits 0")
    p = subprocess.run([FORMATION_CMD, "--scenario", TRACK, "--shape", "star"], capture_output=True, text=True,
                       timeout=10)
    check(p.returncode == 2 and "--shape" in p.stderr, "an unknown shape: exit 2 naming --shape (%d)" % p.returncode)
    import sys
    runs = os.path.join(RUNS, "by_hand")
    before = set(os.listdir(runs)) if os.path.isdir(runs) else set()   # this run's folder is a new one
    launcher = subprocess.Popen([sys.executable, os.path.join(ROOT, "tools", "launch", "run.py"), TRACK, "--speed", "2",
                                 "--duration", "30", "--quiet", "--no-plots", "--runs-dir", runs],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    url, deadline = None, time.monotonic() + 60
    while url is None and time.monotonic() < deadline and launcher.poll() is None:
        time.sleep(0.2)
        found = sorted(os.path.join(runs, d, "bus.url") for d in set(os.listdir(runs)) - before) \
            if os.path.isdir(runs) else []
        if found and os.path.exists(found[-1]):
            url = open(found[-1]).read().strip() or None
    time.sleep(3.0)                           # some seconds of the run first (2x real time)
    # the run folder gives the bus and the key the command is signed with (an unsigned one is dropped)
    sent = subprocess.run([FORMATION_CMD, "--scenario", TRACK, "--shape", "wedge",
                           "--run", os.path.dirname(found[-1]) if url else "none"],
                          capture_output=True, text=True, timeout=30)
    out, err = launcher.communicate(timeout=120)
    m = re.search(r"sent wedge, seq (\d+), utime (\d+) us", sent.stdout)
    check(sent.returncode == 0 and m is not None, "formation-cmd sent wedge on the run's bus (%d) %s %s"
          % (sent.returncode, sent.stdout.strip(), sent.stderr.strip()))
    run_dir = re.search(r"^run folder: (.*)$", out, re.M)
    if not m or not run_dir:
        check(False, "the run ended with a run folder: %s" % out[-300:])
        return
    t_sent_ms = int(m.group(2)) // 1000
    rows = exp_000.arena_rows(os.path.join(run_dir.group(1), "bus.lcmlog"))
    for rid in exp_000.FOLLOWERS:
        wedge = [r["t_ms"] for r in rows[rid] if r["formation"] == 3]
        check(wedge and t_sent_ms < wedge[0] <= t_sent_ms + 200,
              "R%d keeps a wedge slot within 200 ms of the command (sent at %d ms): from %s ms"
              % (rid, t_sent_ms, wedge[0] if wedge else "never"))
    import lcmlog
    heard = [msg.formation for ch, _, msg in lcmlog.messages(os.path.join(run_dir.group(1), "bus.lcmlog"),
                                                             {"RADIO_R02"}) if msg.utime // 1000 > t_sent_ms + 100]
    check(heard and all(f == 3 for f in heard), "R02 broadcasts wedge after it: %d of %d broadcasts"
          % (sum(f == 3 for f in heard), len(heard)))
    check("from the bus adopted" in err, "the command center adopts the user's command")


def test_formation_avr():
    """A formation with AVR followers: R02 and R03 on their ATmega328P images (Uno, modes: [formation]) keep a line around a host-built target (scenarios/paper000_avr.yaml, 40 s), beside the same scenario all host-built: each follower's mean slot error from 10 s on within 25 mm of its host-built twin's, zero contacts in both, every status and broadcast of the AVRs counted."""
    text, n = exp_000.avr_twin(open(exp_000.AVR_SCENARIO).read())
    check(n == 2, "two AVR followers made host-built for the twin run (%d)" % n)
    host = os.path.join(RUNS, "paper000_avr_host.yaml")
    with open(host, "w") as f:
        f.write(text)
    got = {}
    for label, p in (("all host-built", host), ("R02, R03 on the AVR", exp_000.AVR_SCENARIO)):
        rc, out, err, run_dir, s = run(p, timeout=900)
        check(rc == 0 and s is not None and s["result"] == "ok", "%s: exit 0, verdict ok (%d) %s"
              % (label, rc, "" if rc == 0 else err.strip()[-300:]))
        if not s:
            return
        v = s["validator"]
        check(v["robot_robot_contacts"] + v["robot_wall_contacts"] + v["robot_obstacle_contacts"] == 0,
              "%s: zero contacts (robot-robot %d, wall %d), min separation %.0f mm"
              % (label, v["robot_robot_contacts"], v["robot_wall_contacts"], v["min_separation_mm"]))
        got[label] = exp_000.formation_numbers(os.path.join(run_dir, "bus.lcmlog"))
        if p != host:
            st = exp_000.avr_statuses(err + open(os.path.join(run_dir, "stderr.txt")).read())
            for rid in exp_000.AVR_FOLLOWERS:
                a = st.get(rid, (0, 0, -1))
                check(a[0] >= 395 and a[1] >= 395 and a[2] == 0,
                      "R%02d's image sent a status and a broadcast every 100 ms of the 40 s (>= 395 each), no bad "
                      "frame: %d statuses, %d broadcasts, %d bad frames" % ((rid,) + a))
    h, a = got.get("all host-built"), got.get("R02, R03 on the AVR")
    for rid in exp_000.AVR_FOLLOWERS if h and a else ():
        check(a[rid][2] >= 390 and abs(a[rid][0] - h[rid][0]) <= 25.0 and a[rid][0] < 150.0,
              "R%02d on the AVR keeps its line slot: mean true slot error from 10 s on %.1f mm, host-built %.1f mm "
              "(within 25 mm of it, under 150), at the end %.1f / %.1f mm, in the line %d samples"
              % (rid, a[rid][0], h[rid][0], a[rid][1], h[rid][1], a[rid][2]))


def metric_rows(err_of, t_end_ms=10000, target_v_mm_s=0.0):
    """Synthetic rows of exp_000: the target at (1000 + v t, 1000) heading +x, the line's slots (0, -400 k), each
    follower err_of(rid, t_ms) mm behind its slot (along -x) at each 100 ms sample, an event every second."""
    rows = {}
    for k, rid in enumerate(exp_000.FOLLOWERS, 1):
        rows[rid] = []
        for t in range(0, t_end_ms, 100):
            tx = 1000.0 + target_v_mm_s * t * 1e-3
            rows[rid].append({"t_ms": t, "id": rid, "x": tx - err_of(rid, t), "y": 1000.0 - 400.0 * k, "th": 0.0,
                              "tx": tx, "ty": 1000.0, "tth": 0.0, "formation": 1, "fwd": 0, "left": -400 * k,
                              "event": int(t % 1000 == 0)})
    return rows


def test_paper000_metric():
    """exp_000's metric on rows built by hand: the formation first forms when every follower is within 10 cm at
    once (5.0 s here), shares count from then on (R2 5/5 events; from its own first sample under 10 cm 7/8), a
    formation that never forms counts no sample; the step's-goal bound falls 75 mm a step behind a slot moving
    200 mm a step at 125 mm/s; after a 1.3 m switch the bound is below the paper's R2 share under every reading
    but "each formation from its own forming", and report_readings() writes a row per reading and names it."""
    def err(rid, t):
        return {2: 200.0 if t < 2000 or 3000 <= t < 4000 else 50.0, 3: 150.0 if t < 3000 else 90.0, 4: 40.0,
                5: 300.0 if t < 5000 else 0.0}[rid]
    rows = metric_rows(err)
    t0 = exp_000.formed_ms(rows)
    check(t0 == 5000, "formed at the first sample with all four within 100 mm: %s ms (want 5000)" % t0)
    got = {rid: exp_000.shares(rows[rid], t0)["event"] for rid in exp_000.FOLLOWERS}
    want = {2: (100.0, 100.0, 5), 3: (0.0, 100.0, 5), 4: (100.0, 100.0, 5), 5: (100.0, 100.0, 5)}
    check(got == want, "shares from the forming (8 cm %%, 10 cm %%, events): %s (want %s)" % (got, want))
    own = exp_000.shares(rows[2])["event"]
    check(own == (87.5, 87.5, 8), "R2 from its own first sample under 10 cm: %s (want 7 of 8 events, 87.5 %%)"
          % (own,))
    never = metric_rows(lambda rid, t: 300.0 if rid == 5 else 0.0)
    t1 = exp_000.formed_ms(never)
    check(t1 == exp_000.NEVER and exp_000.shares(never[2], t1)["event"] == (0.0, 0.0, 0),
          "R5 never within 10 cm: never formed (%s), R2 counts no sample: %s" % (t1, exp_000.shares(never[2], t1)))
    moving = metric_rows(lambda rid, t: 0.0, t_end_ms=5000, target_v_mm_s=200.0)
    goals = exp_000.step_goals(moving[2], 125.0, 1000)
    e = [round(exp_000.goal_error_mm(r), 1) for r in goals]
    check(e == [0.0, 75.0, 150.0, 225.0], "step's goal at 125 mm/s behind a slot 200 mm a step ahead: %s mm "
                                          "(want 0, 75, 150, 225)" % e)
    # A 1.3 m switch at 5 s (line -> column, R2's slot 1300 mm back): no reading reaches 96.3 % for R2
    switch = metric_rows(lambda rid, t: 0.0, t_end_ms=30000)
    for rid in exp_000.FOLLOWERS:
        for r in switch[rid]:
            if r["t_ms"] >= 5000:
                r.update(formation=2, fwd=-1300 * (1 if rid == 2 else 0) - 300 * (rid - 1), left=0)
    readings = [f(switch) for _, f in exp_000.BOUND_READINGS]
    r2 = [round(rd[2][0], 1) for rd in readings]
    check(len(readings) == 5 and all(x < exp_000.PAPER[2][0] for x in r2[:2] + r2[3:]),
          "R2's bound after a 1.3 m switch, under the readings: %s %% (all but 'each formation from its own "
          "forming' below the paper's 96.3 %%)" % r2)
    import contextlib
    import io
    import results
    table = results.Results("000", "t").table("t", "")
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        reached = exp_000.report_readings([readings, readings], table)
    rows = [r for r in table.rows if r["quantity"].startswith("bound under a reading: ")]
    each = exp_000.BOUND_READINGS[2][0]
    check(reached == [each] and len(rows) == 5 and rows[0]["ours"].startswith("56.7 / ") and
          rows[0]["verdict"].startswith("below the paper's for R2") and rows[2]["verdict"] ==
          "reaches the paper's shares" and "a reading under which the bound reaches the paper's shares: " + each
          in out.getvalue(), "report_readings: 5 table rows (the paper's metric: %s, %s), only 'each formation from "
          "its own forming' reaching the paper's shares here, and said so: %s"
          % (rows[0]["ours"] if rows else None, rows[0]["verdict"] if rows else None, reached))


TESTS = [test_paper000_metric, test_paper000_arena, test_paper000_central, test_paper000_ours, test_paper000_by_hand,
         test_formation_avr]

if __name__ == "__main__":
    print("usage: it_paper000 is a module of tests/integration/run_all.py: "
          "run_all.py paper000_metric paper000_arena paper000_central paper000_ours paper000_by_hand formation_avr")

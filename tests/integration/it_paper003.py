from itest import ROOT, HERE, RUNS, check, run, scn  # noqa: F401
"""Paper 003 (issue 16): the camera's markers for many robots, and the Drill."""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(ROOT, "tools"))
import grid_log  # noqa: E402
import chain_log  # noqa: E402  (tools/log/chain_log.py)
import lcmlog  # noqa: E402


def check_camera_ids(name):
    """Run scenario name (nine robots and the object standing still) and check every id in every frame."""
    rc, out, err, run_dir, s = run(scn(name))
    check(rc == 0 and s is not None and s["result"] == "ok", "%s run exits 0 (%d) %s" % (name, rc, err.strip()[-300:]))
    if not run_dir:
        return
    got = grid_log.camera_check(os.path.join(run_dir, "bus.lcmlog"))
    frames, per = got["frames"], got["markers"]
    check(frames >= 50, "%d camera frames in 2 s (>= 50)" % frames)
    for key in ["R%02d" % i for i in range(1, 10)] + ["object"]:
        e = per.get(key, {"frames": 0, "worst_mm": 1e9, "worst_deg": 1e9, "rms_mm": 1e9})
        check(e["frames"] == frames and e["worst_mm"] <= 5.0 and e["worst_deg"] <= 2.0,
              "%s in %d of %d frames, worst %.2f mm (rms %.2f), heading worst %.2f deg (limits 5 mm, 2 deg)"
              % (key, e["frames"], frames, e["worst_mm"], e["rms_mm"], e["worst_deg"]))
    check(got["unknown_ids"] == 0 and got["repeated_ids"] == 0,
          "no id of a robot that is not there (%d), none twice in a frame (%d)" % (got["unknown_ids"], got["repeated_ids"]))


def test_camera_ids():
    """Nine robots (ids 1-9: three shapes in three sizes) and the object under the emulated camera: each id in every frame within 5 mm and 2 deg, no stray ids."""
    check_camera_ids("camera_ids")


def test_camera_apriltag():
    """The same nine robots and the object wearing AprilTags (tag36h11, markers: apriltag) under the emulated camera: each id in every frame within 5 mm and 2 deg, no stray ids."""
    check_camera_ids("camera_ids_apriltag")


def object_cell(s, grid=(100, 100, 170)):
    """The left cell of the Drill object (it lies on col, col + 1) from its true end in summary.json."""
    x, y = s["objects"][0]["end_mm"][:2]
    ox, oy, cell = grid
    return int(math.floor((x - ox) / cell - 0.5)), int(math.floor((y - oy) / cell))


def check_drill_verdict(s):
    """The Drill's verdict from summary.json: the object on its corner cells, no cell conflict, no contact."""
    v = s["validator"]
    check(object_cell(s) == (0, 6), "the object ends on cells (0..1, 6), the corner: its left cell %s, centre %s mm"
          % (object_cell(s), s["objects"][0]["end_mm"]))
    check(v["cell_conflicts"] == 0, "zero cell conflicts (%s)" % v["cell_conflicts"])
    check(v["robot_robot_contacts"] == 0 and v["robot_wall_contacts"] == 0,
          "zero robot-robot (%d) and robot-wall (%d) contacts" % (v["robot_robot_contacts"], v["robot_wall_contacts"]))


def check_self_calibrated(err):
    """The Drill's camera calibrated itself through images (sim/camera/selfcal.h), not on the renderer's intrinsics."""
    cal = re.search(r"camera: calibration (self|oracle)\b.*", err)
    check(cal is not None and cal.group(1) == "self",
          "the camera calibrated itself (chessboard views, the board on the floor): %s" % (cal.group(0) if cal else None))


def test_drill():
    """S003-1's Drill, the camera (self-calibrated) the command center's only position source: the object ends in the corner cells (0..1, 6), zero cell conflicts, zero contacts."""
    rc, out, err, run_dir, s = run(os.path.join(ROOT, "scenarios", "paper003_drill.yaml"))
    check(rc == 0 and s is not None and s["result"] == "ok", "Drill run exits 0 (%d) %s" % (rc, err.strip()[-400:]))
    if not s:
        return
    check_drill_verdict(s)
    check_self_calibrated(err)
    done = re.search(r"drill: done at ([\d.]+) s: (\d+) commands \((\d+) heading trims\)", err)
    check(done is not None and int(done.group(2)) - 2 * int(done.group(3)) == 26,
          "the command center reports the Drill done: 26 commands (3 + 4 + 5 moves, 6 turns, 3 x 2 + 2 pushes) and "
          "two per heading trim: %s" % (done.group(0) if done else err.strip()[-300:]))
    check("team A R01 -> (2, 2), R02 -> (3, 2); team B R03 -> (4, 6); pushes 3 + 2" in err,
          "S003-1's roles (mirrored): team A R01 (2, 2), R02 (3, 2); team B R03 (4, 6); 3 + 2 pushes")


def test_drill_avr():
    """S003-1's Drill with all three robots on their ATmega16A images (Spark V board) in simavr in lockstep: each applies the camera fixes (its status counts them), the object ends in the corner, zero cell conflicts and contacts, each robot's worst robot_step reported within the 10 ms tick."""
    with open(os.path.join(ROOT, "scenarios", "paper003_drill.yaml")) as f:
        text, n = re.subn(r"^(  - \{id: \d+, )(start: )", r"\1firmware: atmega16, board: sparkv, \2", f.read(),
                          flags=re.M)
    check(n == 3, "three robot lines put on the AVR (%d)" % n)
    os.makedirs(RUNS, exist_ok=True)
    path = os.path.join(RUNS, "paper003_drill_avr.yaml")
    with open(path, "w") as f:
        f.write(text)
    rc, out, err, run_dir, s = run(path, timeout=900)
    check(rc == 0 and s is not None and s["result"] == "ok", "the three-AVR Drill exits 0 (%d) %s" % (rc, err.strip()[-400:]))
    if not s:
        return
    check_drill_verdict(s)
    err_all = err + (open(os.path.join(run_dir, "stderr.txt")).read() if run_dir else "")
    steps = dict(re.findall(r"^(R\d\d): AVR atmega16 .*robot_step: worst (\d+) cycles", err_all, re.M))
    check(sorted(steps) == ["R01", "R02", "R03"] and all(0 < int(c) < 73728 for c in steps.values()),
          "each robot's worst robot_step in cycles, under the 10 ms tick's 73728 at 7.3728 MHz: %s" % steps)
    # the robots' own count of the camera fixes they applied: their last statuses (the bug: 0 of 1498 sent)
    last = {}
    for m in lcmlog.messages(os.path.join(run_dir, "bus.lcmlog"), channels=["STATUS_R01", "STATUS_R02", "STATUS_R03"]):
        if m.msg is not None:
            last[m.channel] = m.msg.pose_fixes
    check(len(last) == 3 and all(f >= 100 for f in last.values()),
          "each AVR robot applied >= 100 camera fixes (one a status, 100 ms): %s" % last)


def test_drill_mqtt():
    """S003-1's Drill over paper 003's whole Wi-Fi chain (paper003_drill_mqtt.yaml, seed 1, wall clock): cc -> LCM -> mqtt-bridge -> Mosquitto -> a relay per robot -> the UART of its ATmega16 image in simavr, and back. The object ends in the corner, zero cell conflicts and contacts; every status through the chain (10 a second, none bad), every grid command down; each robot applied at least 90 % of the camera fixes the bridge carried down; the command-to-motion latency through the chain (median, worst) printed and bounded."""
    rc, out, err, run_dir, s = run(os.path.join(ROOT, "scenarios", "paper003_drill_mqtt.yaml"), "--speed", "1",
                                   timeout=600)
    check(rc == 0 and s is not None and s["result"] == "ok",
          "the Drill over the chain exits 0 (%d) %s" % (rc, err.strip()[-400:] if rc else ""))
    if not s:
        return
    check_drill_verdict(s)
    check_self_calibrated(err)
    done = re.search(r"drill: done at ([\d.]+) s: (\d+) commands", err)
    check(done is not None, "the command center reports the Drill done: %s" % (done.group(0) if done else None))
    topics = (s.get("mqtt") or {}).get("topics", {})
    last = {}
    for m in lcmlog.messages(os.path.join(run_dir, "bus.lcmlog"), channels=["STATUS_R%02d" % i for i in (1, 2, 3)]):
        if m.msg is not None:
            last[m.channel[-3:]] = m.msg.pose_fixes
    want, tasks = int(s["sim_time_s"] * 10), 0
    for rid in ("R01", "R02", "R03"):
        t = {k: topics.get("%s/%s" % (rid, k), {}) for k in ("status", "task", "pose_fix", "heartbeat")}
        print("    %s per topic: %s" % (rid, ", ".join("%s %s (bad %s)" % (k, v.get("messages"), v.get("bad"))
                                                       for k, v in t.items())))
        check(t["status"].get("messages", 0) >= want - 3 and t["status"].get("bad") == 0,
              "%s: %s statuses up through the chain in %.1f s (want %d), %s bad"
              % (rid, t["status"].get("messages"), s["sim_time_s"], want, t["status"].get("bad")))
        sent = t["pose_fix"].get("messages", 0)
        check(sent >= want * 0.8 and t["pose_fix"].get("bad") == 0 and last.get(rid, 0) >= 0.9 * sent,
              "%s: applied %s of the %d camera fixes the bridge carried down (>= 90 %%: each for the robot's "
              "last status; at least 8 a second, none bad)" % (rid, last.get(rid), sent))
        tasks += t["task"].get("messages", 0) if t["task"].get("bad") == 0 else 0
    check(done is not None and tasks >= int(done.group(2)),
          "%d grid commands down through the chain, none bad, for the Drill's %s" % (tasks, done and done.group(2)))
    lat = chain_log.latencies(os.path.join(run_dir, "bus.lcmlog"), [1, 2, 3])
    every = sorted(x * 1e3 for v in lat.values() for x in v)
    med, worst = (every[len(every) // 2], every[-1]) if every else (None, None)
    print("    command to motion through the chain: median %s ms, worst %s ms over %d commands"
          % (med and "%.1f" % med, worst and "%.1f" % worst, len(every)))
    check(len(every) >= 20 and med <= 100 and worst <= 200,
          "command to motion through the chain over %d commands (>= 20): median %s ms, worst %s ms (at most 100, 200)"
          % (len(every), med and "%.1f" % med, worst and "%.1f" % worst))


def test_drill_crossing():
    """Crossing paths: R2's path runs through (2,1), the cell behind R1 parked at (2,2). The command center holds R2 out, first while R1 is in it, then for R1's back; after 30 s it fails the Drill naming why (exit 1), with zero contacts and cell conflicts."""
    rc, out, err, run_dir, s = run(scn("drill_crossing"))
    check(rc == 1 and s is not None and s["result"] == "failed", "the crossing Drill fails, exit 1 (%d)" % rc)
    check("drill: R02 waits at 3.00 s: cell (2, 1) is not free yet: R01 is in it" in err,
          "R02 is held out of (2, 1) while R01 is in it")
    m = re.search(r"drill: failed at [\d.]+ s: R02 waited 30 s for cell \(2, 1\): R01's back reaches into it", err)
    check(m is not None, "the Drill fails naming the cell and R01's back: %s" % (m.group(0) if m else err.strip()[-300:]))
    v = s["validator"] if s else {}
    check(v.get("robot_robot_contacts") == 0 and v.get("cell_conflicts") == 0,
          "zero robot-robot contacts (%s) and cell conflicts (%s)" % (v.get("robot_robot_contacts"), v.get("cell_conflicts")))


def test_drill_turn_sweep():
    """A turn in place beside a passing robot: R1 in (2,1) must turn L from E to N while R2 drives east from (1,0) through (2,0), cells R1's back sweeps (griddrill_turn_sweep(): 123.1 mm back corners, 170 mm cells). The command center holds R1's turn, naming the swept cell, until R2 is past (2,0); both robots reach their role cells, and the Drill ends in the corner with zero contacts and cell conflicts."""
    rc, out, err, run_dir, s = run(scn("drill_turn_sweep"))
    check(rc == 0 and s is not None and s["result"] == "ok", "the Drill exits 0 (%d) %s" % (rc, err.strip()[-400:]))
    if not s:
        return
    check_drill_verdict(s)
    check("drill: R01 waits at 0.60 s: cell (2, 2) is not free yet: its turn sweeps (1, 0): R02 is in it" in err,
          "R01's turn is held while R02 is in (1, 0), a cell it sweeps")
    log = os.path.join(run_dir, "bus.lcmlog")
    first = next((m.msg for m in lcmlog.messages(log, channels=("TASK_R01",))), None)
    check(first is not None and chr(first.arg) == "L", "R01's first command is its turn L (%s)"
          % (chr(first.arg) if first else None))
    if first is None:
        return
    tracks = grid_log.tracks(log)
    r2 = [p for p in tracks["R02"] if p[0] >= first.utime * 1e-6]
    x = r2[0][1] if r2 else 0.0
    check(first.utime * 1e-6 > 3.0 and x > 610 + 50,
          "R01 turns at %.2f s (> 3 s), R02 then at x %.0f mm, past (2, 0) by more than its 50 mm half width "
          "(> 660 mm)" % (first.utime * 1e-6, x))
    # both reach their role cells: at the Drill's "placed" time, each robot's axle (truth) within 35 mm
    # of its role cell's centre (half a 170 mm cell, 85 mm, less the body's 50 mm half width: the body in its cell)
    roles = re.search(r"team A R01 -> \((\d+), (\d+)\), R02 -> \((\d+), (\d+)\)", err)
    placed = re.search(r"drill: placed at ([\d.]+) s", err)
    check(roles is not None and placed is not None, "the roles of R01, R02 and the placing time on stderr: %s, %s"
          % (roles and roles.group(0), placed and placed.group(0)))
    if not (roles and placed):
        return
    t = float(placed.group(1))
    for rid, col, row in (("R01", roles.group(1), roles.group(2)), ("R02", roles.group(3), roles.group(4))):
        cx, cy = 100 + 170 * (int(col) + 0.5), 100 + 170 * (int(row) + 0.5)
        p = next((q for q in tracks[rid] if q[0] >= t), tracks[rid][-1])
        d = math.hypot(p[1] - cx, p[2] - cy)
        check(d <= 35.0, "%s at the placing (%.2f s) in its role cell (%s, %s): %.1f mm from its centre (<= 35 mm)"
              % (rid, t, col, row, d))


def test_drill_paper_method():
    """S003-1's Drill, seed 1, with the camera on paper 003's own method (camera.method: paper: the marker's bounding-box centre in pixels, p_cell and the cell from the reference square, heading toward the dot; no camera model, so no parallax correction). The camera says so on stderr and does not calibrate itself; the run ends with a verdict, printed (exit 0 with the object in the corner and no contact, or exit 1 with its cause named; never a crash or a silent end); the camera's error against the truth is printed and bounded: of the robots' poses within half a cell (85 mm) of their own robot, the rms is above 3 mm (the self-calibrated camera's worst in this Drill is 2.9 mm, and this method corrects no parallax: markers 42 mm up seen from 1600 mm, 2.7 % of their distance from the camera's foot, 23 mm at the grid's corners, beside the bounding box's offset from a triangle's centre, up to a quarter of its 40 mm radius) and under 30 mm; the poses farther off (a wrong robot named) are counted, at most 1 % of them; the heading error is printed."""
    with open(os.path.join(ROOT, "scenarios", "paper003_drill.yaml")) as f:
        text = f.read()
    check("\ncamera:\n" in text, "paper003_drill.yaml has a camera section")
    os.makedirs(RUNS, exist_ok=True)
    path = os.path.join(RUNS, "paper003_drill_paper_method.yaml")
    with open(path, "w") as f:
        f.write(text.replace("\ncamera:\n", "\ncamera:\n  method: paper\n", 1))
    rc, out, err, run_dir, s = run(path)
    said = re.search(r"^camera: method paper .*", err, re.M)
    check(said is not None and "bounding-box centre" in said.group(0) and "reference square" in said.group(0),
          "the camera says it uses paper 003's method: %s" % (said.group(0) if said else err.strip()[-300:]))
    check(re.search(r"^camera: calibration (self|oracle)", err, re.M) is None,
          "and it did not calibrate itself or take the oracle (no 'camera: calibration' line)")
    check(rc in (0, 1) and s is not None and s["result"] in ("ok", "failed"),
          "the run ends with a verdict: exit %d, result %s" % (rc, s and s["result"]))
    if not s:
        return
    v = s["validator"]
    cause = re.search(r"drill: failed at .*|arena: failed: .*", err)
    print("    verdict: %s (exit %d); object end %s mm; contacts robot-robot %s, wall %s; cell conflicts %s%s"
          % (s["result"], rc, s["objects"][0]["end_mm"][:2] if s.get("objects") else None, v.get("robot_robot_contacts"),
             v.get("robot_wall_contacts"), v.get("cell_conflicts"), "; cause: " + cause.group(0) if cause else ""))
    if rc == 0:
        check_drill_verdict(s)
    else:
        check(cause is not None, "a failed run names its cause: %s" % (cause.group(0) if cause else err.strip()[-300:]))
    got = grid_log.robot_errors(os.path.join(run_dir, "bus.lcmlog"), far_mm=85.0)
    rob = got["robots"]
    n = sum(e["poses"] for e in rob.values())
    rms = math.sqrt(sum(e["rms_mm"] ** 2 * e["poses"] for e in rob.values()) / n) if n else float("nan")
    print("    camera error (paper 003's method), poses within 85 mm of their robot: %s"
          % "; ".join("%s %d poses, rms %.1f mm, worst %.1f mm, heading median %.1f deg (p95 %.1f)"
                      % (k, e["poses"], e["rms_mm"], e["worst_mm"], e["heading_median_deg"], e["heading_p95_deg"])
                      for k, e in sorted(rob.items())))
    print("    farther off: %d poses (first %s)" % (got["far"], got["first_far"]))
    check(sorted(rob) == ["R01", "R02", "R03"] and n >= 300,
          "the camera saw R01, R02, R03 (%s) in %d poses (>= 300: 30 frames a second)" % (sorted(rob), n))
    check(3.0 < rms < 30.0, "the robots' camera error on paper 003's method: rms %.1f mm (3 < rms < 30)" % rms)
    check(got["far"] <= 0.01 * (n + got["far"]), "poses more than 85 mm from their robot: %d of %d (<= 1 %%)"
          % (got["far"], n + got["far"]))


def test_cell_conflict_counted():
    """Two robots driving head-on on a grid of 400 mm cells: the validator counts cell conflicts and names the pair."""
    with open(scn("head_on")) as f:
        text = f.read()
    path = os.path.join(RUNS, "head_on_grid.yaml")
    with open(path, "w") as f:
        f.write(text.replace("name: head_on", "name: head_on_grid") +
                "grid: {cols: 5, rows: 2, cell_mm: 400, origin_mm: [0, 100]}\n")
    rc, out, err, run_dir, s = run(path)
    v = s["validator"] if s else {}
    check((v.get("cell_conflicts") or 0) >= 1 and v["first_cell_conflict"]["a"] == "R01" and v["first_cell_conflict"]["b"] == "R02",
          "cell conflicts counted (>= 1), the first R01 and R02: %s at %s" % (v.get("cell_conflicts"), v.get("first_cell_conflict")))


TESTS = [test_camera_ids, test_camera_apriltag, test_drill, test_drill_avr, test_drill_mqtt, test_drill_crossing, test_drill_turn_sweep, test_drill_paper_method, test_cell_conflict_counted]

if __name__ == "__main__":
    print("usage: python3 tests/integration/run_all.py NAME ... (it_paper003: paper 003's integration tests: %s)"
          % ", ".join(t.__name__[5:] for t in TESTS))

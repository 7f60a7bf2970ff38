#!/usr/bin/env python3
"""test_viewer: the browser viewer (tools/viewer) in a real headless Chromium.

Records a short run of the default scenario, then:
  replay  the clock starts when the page opens (not with the server); the
          scale bar is as long as it says and the mm axes are labelled; the
          page drawn from the log puts every robot where the log's truth
          says at the tick the page shows (within 3 px), follows a seek on the
          timeline with R01's path drawn from the log's start to the tick
          shown, and refuses a bad speed with a message (nothing sent);
  live    attached to a running lockstep at speed 1 (a target and two
          followers, tests/integration/scenarios/viewer_formation.yaml):
          pause stops the ticks (counted by an independent LCM listener) and
          resume restarts them; a formation switch from the page goes out on
          FORMATION_CMD and is drawn; a bad task value is refused on the page
          with nothing sent; a click on the map moves the target robot there
          through the command center (TASK_REQUEST), checked against the truth.
Exit status 0 when every check passes, 1 otherwise. Needs chromium,
chromedriver (Debian) and selenium (build/venv).

Usage: build/venv/bin/python tests/integration/test_viewer.py [--keep] [--screenshot PNG]
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.path.join(ROOT, "build")
sys.path.insert(0, os.path.join(BUILD, "lcmtypes", "python"))
sys.path.insert(0, os.path.join(ROOT, "tools", "viewer"))
from browser import browser, post_control, start_viewer  # noqa: E402
failures = []


def check(ok, what):
    print("  %s   %s" % ("ok" if ok else "FAIL", what), flush=True)
    if not ok:
        failures.append(what)


def post(url, body):
    return post_control(url, body)   # as the page does: JSON with the page's token


def truth_by_tick(log):
    import lcm
    import ftb
    out = {}
    for ev in lcm.EventLog(log, "r"):
        if ev.channel == "SIM_TICK":
            m = ftb.sim_tick_t.decode(ev.data)
            out[m.tick] = {t.robot_id: (t.x_mm, t.y_mm) for t in m.truth}
    return out


# where the page drew robot id's body, and where the truth maps to on screen (page pixels)
PLACE_JS = """
const g = document.getElementById(arguments[0]);
const world = document.getElementById('world');
const b = g.querySelector('.body').getBoundingClientRect();
const p = document.getElementById('map').createSVGPoint();
p.x = arguments[1]; p.y = arguments[2];
const q = p.matrixTransform(world.getScreenCTM());
return [b.x + b.width / 2, b.y + b.height / 2, q.x, q.y, Number(g.dataset.tick)];
"""


def wait_for(pred, timeout=10.0):
    t0 = time.time()
    while time.time() - t0 < timeout:
        v = pred()
        if v:
            return v
        time.sleep(0.1)
    return None


def replay_checks(drv, log, screenshot):
    truth = truth_by_tick(log)
    p, url = start_viewer(["--log", log])
    try:
        time.sleep(3.0)   # the server waits: the replay's clock must start with the page, not with the server
        drv.get(url)
        check(wait_for(lambda: drv.execute_script("return document.body.dataset.tick")) is not None,
              "replay: the page draws ticks")
        first = int(drv.execute_script("return document.body.dataset.tick"))
        check(first <= 250, "replay: the clock starts when the page opens (first tick drawn %d, 3 s after the "
              "server started: <= 250; a clock started with the server would show 300 or more)" % first)
        axes_checks(drv)
        post(url, {"action": "pause"})   # first: a seek while playing runs on under load
        st, _ = post(url, {"action": "seek", "t_s": 12.5})
        time.sleep(0.5)
        for rid in (1, 2, 3):
            name = "robot-R%02d" % rid
            tick = int(drv.execute_script("return document.getElementById(arguments[0]).dataset.tick", name))
            x, y = truth[tick][rid]
            cx, cy, ex, ey, _ = drv.execute_script(PLACE_JS, name, x, y)
            err = ((cx - ex) ** 2 + (cy - ey) ** 2) ** 0.5
            check(err <= 3.0, "replay: R%02d drawn at (%.1f, %.1f) px, truth of tick %d maps to (%.1f, %.1f): "
                  "%.2f px <= 3" % (rid, cx, cy, tick, ex, ey, err))
        check(1240 <= tick <= 1260, "replay: after a seek to 12.5 s the page shows tick %d (1250 +- 10)" % tick)
        x0, y0 = truth[min(k for k in truth if k >= 0)][1]   # the log's first tick (negative: the end-of-run ticks)
        pts = drv.execute_script("return document.querySelector('#paths polyline').getAttribute('points')").split()
        fx, fy = map(float, pts[0].split(",")) if pts else (float("nan"), float("nan"))
        xe, ye = truth[tick][1]
        lx, ly = map(float, pts[-1].split(",")) if pts else (float("nan"), float("nan"))
        check(len(pts) > 50 and math.hypot(fx - x0, fy - y0) <= 6 and math.hypot(lx - xe, ly - ye) <= 10,
              "replay: R01's path after the seek runs from the log's start (%.0f, %.0f; truth %.0f, %.0f) to the "
              "tick shown (%.0f, %.0f; truth %.0f, %.0f), %d points" % (fx, fy, x0, y0, lx, ly, xe, ye, len(pts)))
        drv.find_element("id", "speed").clear()
        drv.find_element("id", "speed").send_keys("fast")
        drv.find_element("id", "set-speed").click()
        msg = drv.find_element("id", "message").text
        check("nothing sent" in msg, "replay: a bad speed is refused on the page: %r" % msg)
        code, answer = post(url, {"action": "speed", "speed": 1e9})
        check(code == 400 and "speed" in answer.get("error", ""),
              "replay: the server refuses speed 1e9 too (HTTP %d: %s)" % (code, answer.get("error")))
        if screenshot:
            drv.save_screenshot(screenshot)
            print("  screenshot: %s" % screenshot)
    finally:
        p.kill()


SCALE_JS = """
const bar = document.getElementById('scale-bar');
if (!bar) return null;
const line = bar.querySelector('line').getBoundingClientRect();
const world = document.getElementById('world').getScreenCTM();
return [Number(bar.dataset.lengthMm), line.width, world.a,
        document.querySelectorAll('#axes text').length,
        Array.from(document.querySelectorAll('#axes text')).map(t => t.textContent)];
"""


def axes_checks(drv):
    """The scale bar is as long on the page as its label says at the map's scale; mm axes are labelled."""
    got = drv.execute_script(SCALE_JS)
    if got is None:
        return check(False, "replay: a scale bar is drawn")
    length_mm, width_px, px_per_mm, n_labels, labels = got
    check(length_mm > 0 and abs(width_px - length_mm * px_per_mm) <= 3,
          "replay: the scale bar of %g mm is %.1f px on the page, %.1f px at the map's scale" %
          (length_mm, width_px, length_mm * px_per_mm))
    check(n_labels >= 6 and "x [mm]" in labels and "y [mm]" in labels and "0" in labels,
          "replay: mm axes labelled (%d labels: %s)" % (n_labels, ", ".join(labels[:8])))


# the page pixel of world point (x, y) [mm], as an offset from the map's centre (selenium clicks there)
CLICK_JS = """
const map = document.getElementById('map'), r = map.getBoundingClientRect();
const p = map.createSVGPoint();
p.x = arguments[0]; p.y = arguments[1];
const q = p.matrixTransform(document.getElementById('world').getScreenCTM());
return [q.x - (r.x + r.width / 2), q.y - (r.y + r.height / 2)];
"""


def sim_control_actions(controls):
    """The SIM_CONTROL actions seen, in order, by name."""
    import ftb
    names = {ftb.sim_control_t.ACTION_PAUSE: "pause", ftb.sim_control_t.ACTION_RESUME: "resume",
             ftb.sim_control_t.ACTION_SPEED: "speed"}
    return [names.get(a, "action %d" % a) for _, a in sorted(controls)]


def live_checks(drv, runs):
    """A run at speed 1: the page follows it; pause holds the ticks, resume restarts them;
    formation switch, a refused task, a robot moved by a click."""
    import lcm
    import ftb
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.support.ui import Select
    run = subprocess.Popen([sys.executable, os.path.join(ROOT, "tools", "launch", "run.py"),
                            os.path.join(ROOT, "tests", "integration", "scenarios", "viewer_formation.yaml"),
                            "--speed", "1", "--duration", "60",
                            "--quiet", "--no-plots", "--runs-dir", runs], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
    run_dir = wait_for(lambda: next((os.path.join(runs, d) for d in os.listdir(runs)
                                     if os.path.exists(os.path.join(runs, d, "run.id"))), None))
    with open(os.path.join(run_dir, "bus.url")) as f:
        url = f.read().strip()
    seen = {"ticks": [], "controls": [], "formation": [], "requests": [], "truth": {}, "status": {}}
    lc = lcm.LCM(url)

    def on_tick(ch, data):
        m = ftb.sim_tick_t.decode(data)
        seen["ticks"].append((time.time(), m.tick))
        seen["truth"] = {t.robot_id: (t.x_mm, t.y_mm) for t in m.truth}
        seen["target"] = next(((t.x_mm, t.y_mm, t.theta_rad) for t in m.truth if t.robot_id == 1), None)

    def on_control(ch, data):
        seen["controls"].append((time.time(), ftb.sim_control_t.decode(data).action))

    def on_formation(ch, data):
        seen["formation"].append(ftb.formation_cmd_t.decode(data))

    def on_request(ch, data):
        seen["requests"].append(ftb.task_request_t.decode(data))
    lc.subscribe("SIM_TICK", on_tick)
    lc.subscribe("SIM_CONTROL", on_control)
    lc.subscribe("FORMATION_CMD", on_formation)
    lc.subscribe("TASK_REQUEST", on_request)

    def on_status(ch, data):
        m = ftb.robot_status_t.decode(data)
        seen["status"][m.robot_id] = m
    lc.subscribe("STATUS_R.*", on_status)
    stop = []
    threading.Thread(target=lambda: [lc.handle_timeout(100) for _ in iter(lambda: not stop, False)],
                     daemon=True).start()
    p, vurl = start_viewer(["--run", run_dir])
    try:
        drv.get(vurl)
        t0 = wait_for(lambda: int(drv.execute_script("return document.body.dataset.tick || 0")) > 100, 20)
        check(t0 is not None, "live: the page follows the run (tick > 100)")
        t_pause = time.time()
        drv.find_element("id", "pause").click()
        time.sleep(1.0)
        k0 = max(t for _, t in seen["ticks"])
        time.sleep(2.5)
        k1 = max(t for _, t in seen["ticks"])
        check(k1 == k0, "live: paused, no new tick in 2.5 s on the bus (tick %d, then %d)" % (k0, k1))
        drv.find_element("id", "speed").clear()
        drv.find_element("id", "speed").send_keys("-3")
        drv.find_element("id", "set-speed").click()
        msg = drv.find_element("id", "message").text
        check("nothing sent" in msg, "live: speed -3 refused on the page: %r" % msg)
        t_resume = time.time()
        drv.find_element("id", "resume").click()
        time.sleep(2.0)
        k2 = max(t for _, t in seen["ticks"])
        check(k2 >= k1 + 100, "live: resumed, the ticks go on (%d -> %d in 2 s at speed 1)" % (k1, k2))
        # A pause lasts while its controller repeats it (the viewer: every second while paused), so
        # SIM_CONTROL carries one pause and its repeats, then one resume, and no speed (refused on the page).
        ctl = sim_control_actions(seen["controls"])
        n_pause, n_resume, n_speed = ctl.count("pause"), ctl.count("resume"), ctl.count("speed")
        paused_s = t_resume - t_pause
        check(1 <= n_pause <= paused_s + 2 and n_resume == 1 and n_speed == 0 and ctl[-1] == "resume",
              "live: SIM_CONTROL carried the pause with its repeats (%d in %.1f s paused, at most one a second), "
              "one resume last (%d) and no speed (%d: the refused speed sent nothing): %s"
              % (n_pause, paused_s, n_resume, n_speed, ctl))
        formation_checks(drv, seen, Select)
        task_checks(drv, seen, ActionChains)
    finally:
        stop.append(1)
        p.kill()
        run.terminate()
        run.wait(timeout=20)


def formation_checks(drv, seen, Select):
    """Switch line -> column from the page: one FORMATION_CMD, numbered after the newest heard."""
    def slot_errors():   # each follower's true distance to its column slot behind the true target [mm]
        t = seen["target"]
        return {rid: math.hypot(seen["truth"][rid][0] - (t[0] + math.cos(t[2]) * fwd),
                                seen["truth"][rid][1] - (t[1] + math.sin(t[2]) * fwd))
                for rid, fwd in ((2, -300), (3, -600))}
    n0 = len(seen["formation"])
    last = max([m.seq for m in seen["formation"]], default=0)
    Select(drv.find_element("id", "shape")).select_by_value("column")
    drv.find_element("id", "switch").click()
    got = wait_for(lambda: [m for m in seen["formation"][n0:] if m.seq == last + 1], 5)
    e0 = slot_errors()   # as the command goes out, before the page's own checks let the followers move
    m = got[0] if got else None
    check(m is not None and m.formation == 2 and m.n_slots == 2 and list(m.robot_id[:2]) == [2, 3] and
          list(m.forward_mm[:2]) == [-300, -600] and list(m.left_mm[:2]) == [0, 0],
          "live: 'switch' to column sent FORMATION_CMD seq %d: %s" % (last + 1, m and (
              m.formation, list(m.robot_id[:2]), list(m.forward_mm[:2]), list(m.left_mm[:2]))))
    shown = wait_for(lambda: "column" in drv.find_element("id", "formation-now").text, 5)
    check(shown, "live: the page shows the column in force: %r" % drv.find_element("id", "formation-now").text)
    check(wait_for(lambda: drv.find_elements("id", "slot-R03"), 5), "live: the column's slots are drawn")
    roles = lambda: [drv.find_element("css selector", "#row-R%02d .role" % i).text for i in (1, 2, 3)]  # noqa: E731
    wait_for(lambda: roles()[2] == "follower slot 1", 5)
    check(roles()[1:] == ["follower slot 0", "follower slot 1"],
          "live: the panel shows what the robots broadcast: %s" % roles())

    t0 = time.time()
    # A10 step 6: with the target standing, a follower within 100 mm of its slot stands still
    wait_for(lambda: max(slot_errors().values()) < 130, 40)
    e = slot_errors()
    check(min(e0.values()) > 300 and max(e.values()) < 130,
          "live: the followers took the switch: R02, R03 %.0f, %.0f mm from their column slots at the switch, "
          "%.0f, %.0f mm %.0f s later (< 130: paper 000 stops within 100 mm of the slot by its own estimate)" % (e0[2], e0[3], e[2], e[3],
                                                                               time.time() - t0))


def task_checks(drv, seen, ActionChains):
    """A bad task value is refused on the page; a click moves R01 there via the command center."""
    n0 = len(seen["requests"])
    drv.find_element("id", "task-value").clear()
    drv.find_element("id", "task-value").send_keys("far")
    drv.find_element("id", "send-task").click()
    msg = drv.find_element("id", "message").text
    time.sleep(0.5)
    check("nothing sent" in msg and len(seen["requests"]) == n0,
          "live: task value 'far' refused on the page, nothing on TASK_REQUEST: %r" % msg)
    goal = (1800.0, 1500.0)   # R01 starts at (1500, 1200) facing +y: turn -45 deg, drive 424 mm
    drv.find_element("id", "task-robot").send_keys("R01")
    drv.find_element("id", "move-target").click()
    dx, dy = drv.execute_script(CLICK_JS, *goal)
    ActionChains(drv).move_to_element_with_offset(drv.find_element("id", "map"), dx, dy).click().perform()
    got = wait_for(lambda: len(seen["requests"]) >= n0 + 2, 5)
    kinds = [(m.robot_id, m.kind, round(m.value)) for m in seen["requests"][n0:]]
    check(got and kinds[0][:2] == (1, 2) and kinds[1][:2] == (1, 1) and abs(kinds[0][2] + 45) <= 2 and
          abs(kinds[1][2] - 424) <= 10, "live: a click at (1800, 1500) mm asked R01 to turn -45 deg and "
          "drive 424 mm: %s (robot, kind, value)" % kinds)

    def done():   # both tasks finished, the robot idle
        st = seen["status"].get(1)
        return st is not None and st.tasks_done >= 2 and st.active_kind == 0
    check(wait_for(done, 20), "live: R01 reports both requested tasks done")
    time.sleep(0.3)
    x, y = seen["truth"].get(1, (0, 0))
    err = math.hypot(x - goal[0], y - goal[1])
    check(err < 20, "live: R01 drove to the clicked point: true position (%.0f, %.0f) mm, %.1f mm from it "
          "(< 20: the click's pixel is 3.4 mm)" % (x, y, err))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--keep", action="store_true", help="keep the run folder")
    ap.add_argument("--screenshot", help="save a screenshot of the replay page here")
    a = ap.parse_args()
    runs = tempfile.mkdtemp(prefix="ftb-viewer-")
    # 20 s of the default scenario: its tasks are unfinished by then, so the
    # goal of this recording is the duration (else the verdict is "failed")
    scenario = os.path.join(tempfile.mkdtemp(prefix="ftb-viewer-scn-"), "default.yaml")
    with open(os.path.join(ROOT, "scenarios", "default.yaml")) as f, open(scenario, "w") as g:
        g.write(f.read() + "\ngoal: duration\n")
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "launch", "run.py"), scenario,
                        "--speed", "max", "--duration", "20", "--quiet", "--no-plots", "--private-bus",
                        "--runs-dir", runs], capture_output=True, text=True)
    run_dir = [os.path.join(runs, d) for d in os.listdir(runs)][0]
    runs = tempfile.mkdtemp(prefix="ftb-viewer-live-") if not a.keep else runs + "-live"
    os.makedirs(runs, exist_ok=True)
    log = os.path.join(run_dir, "bus.lcmlog")
    check(r.returncode == 0 and os.path.exists(log), "a 20 s run recorded for the viewer (exit %d)" % r.returncode)
    drv = browser()
    try:
        replay_checks(drv, log, a.screenshot)
        live_checks(drv, runs)
    finally:
        drv.quit()
    if not a.keep:
        subprocess.run(["rm", "-rf", runs])
    print("viewer: %s" % ("all checks passed" if not failures else "%d failed" % len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

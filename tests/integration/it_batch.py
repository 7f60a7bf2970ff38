"""The in-process batch mode (tools/launch/run.py --in-process, build/bin/batch): the same truth hash,
verdict and summary as the processes on a real LCM bus, its log read by the log tools, and what it
cannot run refused before it starts."""
import csv
import json
import os
import re
import signal
import subprocess
import time

from itest import ROOT, check, run, scn
import lcmlog

# The default scenario and one per paper that has no camera (paper 003's Drill needs the camera
# emulator, a process with OpenCV of its own: refused in one process, tested below).
SCENARIOS = ["default", "paper000_track", "paper001_t1", "paper002_wedge", "paper004_s1"]
SAME_KEYS = ("truth_hash", "result", "end_reason", "ticks", "sim_time_s", "goal", "failures", "validator",
             "radio", "objects", "robots")


def test_batch_same_hash():
    """Each scenario in one process and over the bus: the same truth hash, verdict, end reason,
    validator counts and per-robot ends; the batch's summary has every field of the bus run's."""
    for name in SCENARIOS:
        path = os.path.join(ROOT, "scenarios", name + ".yaml")
        rc_b, out_b, err_b, dir_b, s_b = run(path, "--in-process")
        rc_p, out_p, err_p, dir_p, s_p = run(path)
        if not s_b or not s_p:
            check(False, "%s: both runs wrote summary.json (batch exit %d %s; bus exit %d %s)"
                  % (name, rc_b, err_b.strip()[-300:], rc_p, err_p.strip()[-300:]))
            continue
        check(rc_b == rc_p, "%s: the same exit status (batch %d, bus %d)" % (name, rc_b, rc_p))
        check(s_b["truth_hash"] == s_p["truth_hash"], "%s: truth hash %s in one process, %s over the bus"
              % (name, s_b["truth_hash"], s_p["truth_hash"]))
        for key in SAME_KEYS:
            check(s_b.get(key) == s_p.get(key), "%s: summary %s the same (%s)"
                  % (name, key, str(s_b.get(key))[:80] if s_b.get(key) == s_p.get(key) else
                     "batch %s, bus %s" % (str(s_b.get(key))[:60], str(s_p.get(key))[:60])))
        missing = sorted(set(s_p) - set(s_b))
        check(not missing, "%s: batch summary.json has every field of the bus run's (missing: %s)"
              % (name, missing or "none"))
        check(s_b.get("layout") == "in-process" and s_p.get("layout") == "processes",
              "%s: the layouts are named (%s, %s)" % (name, s_b.get("layout"), s_p.get("layout")))
        print("    %s: %s, %s; %.0fx in one process, %.0fx over the bus" % (
            name, s_b["truth_hash"], s_b["result"], s_b["realtime_factor"], s_p["realtime_factor"]))
        if name == "default":
            test_batch_same_hash.run_dirs = (dir_b, dir_p)


def test_batch_log():
    """The batch's bus.lcmlog holds what the bus run's log holds (every channel, the same message
    counts but lcm-logger's self test and the end tick's two repeats) and make export reads it."""
    dirs = getattr(test_batch_same_hash, "run_dirs", None)
    if not dirs:
        return check(False, "needs the default runs of batch_same_hash")
    dir_b, dir_p = dirs
    cb = lcmlog.channel_counts(os.path.join(dir_b, "bus.lcmlog"))
    cp = lcmlog.channel_counts(os.path.join(dir_p, "bus.lcmlog"))
    cp.pop("LCM_SELF_TEST", None)
    cp["SIM_TICK"] -= 2   # the bus says the end three times (a lost packet), one process once
    check(cb == cp, "the same messages per channel (batch %s; bus %s)" % (sorted(cb.items())[:4], sorted(cp.items())[:4]))
    log = os.path.join(dir_b, "bus.lcmlog")
    p = subprocess.run(["make", "--no-print-directory", "-C", ROOT, "export", "LOG=" + log], capture_output=True,
                       text=True, timeout=300)
    check(p.returncode == 0, "make export of the batch log exits 0 (%d) %s" % (p.returncode, p.stderr.strip()[-200:]))
    path = os.path.join(dir_b, "csv", "STATUS_R01.csv")
    rows = list(csv.reader(open(path, newline=""))) if os.path.exists(path) else []
    check(len(rows) - 1 == cb.get("STATUS_R01"), "STATUS_R01.csv: %d rows for %s statuses"
          % (len(rows) - 1, cb.get("STATUS_R01")))


def test_batch_refuses():
    """What one process cannot run is refused before a run folder is made, naming it (exit 2): a
    robot on its AVR image under simavr, a robot behind
    the MQTT bridge (paper 003's Wi-Fi chain), the camera; and the flags that need a bus."""
    runs = os.path.join(ROOT, "build", "test-runs", "batch-refused")
    cases = [([scn("avr_square"), "--in-process"], "robot R01 runs its AVR image"),
             ([os.path.join(ROOT, "scenarios", "paper003_drill.yaml"), "--in-process"], "the camera"),
             ([os.path.join(ROOT, "scenarios", "paper003_drill_mqtt.yaml"), "--in-process"],
              "robot R01 is behind a bridge (link: mqtt"),
             ([os.path.join(ROOT, "scenarios", "default.yaml"), "--in-process", "--speed", "1"], "--speed 1 needs the bus"),
             ([os.path.join(ROOT, "scenarios", "default.yaml"), "--in-process", "--view"], "--view needs the bus")]
    for argv, says in cases:
        p = subprocess.run(["python3", os.path.join(ROOT, "tools", "launch", "run.py")] + argv + ["--runs-dir", runs],
                           capture_output=True, text=True, timeout=120)
        check(p.returncode == 2 and says in p.stderr, "%s: exit 2 naming '%s' (exit %d: %s)"
              % (" ".join(os.path.basename(x) for x in argv), says, p.returncode, p.stderr.strip()[-200:]))
    check(not os.path.exists(runs) or not os.listdir(runs), "no run folder made for a refused run")
    p = subprocess.run([os.path.join(ROOT, "build", "bin", "batch"), "--scenario", scn("avr_square")],
                       capture_output=True, text=True, timeout=60)
    check(p.returncode == 2 and "R01" in p.stderr and "simavr" in p.stderr,
          "build/bin/batch refuses it itself: exit %d, %s" % (p.returncode, p.stderr.strip()[-160:]))


def test_batch_interrupted():
    """Ctrl-C (SIGINT to the launcher) ends a run in one process after the tick in progress: exit 130, a
    summary.json that says interrupted at a simulated time short of the duration, the log readable."""
    runs = os.path.join(ROOT, "build", "test-runs")
    p = subprocess.Popen(["python3", os.path.join(ROOT, "tools", "launch", "run.py"),
                          os.path.join(ROOT, "scenarios", "default.yaml"), "--in-process", "--duration", "3000",
                          "--quiet", "--no-plots", "--runs-dir", runs], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True)
    time.sleep(4.0)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    m = re.search(r"^run folder: (.*)$", out, re.M)
    s = json.load(open(os.path.join(os.getcwd(), m.group(1), "summary.json"))) if m else {}
    check(p.returncode == 130, "exit 130 (%d) %s" % (p.returncode, err.strip()[-200:]))
    check(s.get("result") == "interrupted" and 0 < (s.get("sim_time_s") or 0) < 3000,
          "summary.json: %s at %s s of 3000 (%s)" % (s.get("result"), s.get("sim_time_s"), s.get("written_by", "the arena")))
    if m:
        counts = lcmlog.channel_counts(os.path.join(os.getcwd(), m.group(1), "bus.lcmlog"))
        check(counts.get("SIM_TICK", 0) == (s.get("ticks") or 0) + 1, "the log holds every tick and the end: %s SIM_TICK "
              "for %s ticks" % (counts.get("SIM_TICK"), s.get("ticks")))


TESTS = [test_batch_same_hash, test_batch_log, test_batch_refuses, test_batch_interrupted]

if __name__ == "__main__":
    print("usage: it_batch is a module of tests/integration/run_all.py: run_all.py batch_same_hash batch_log "
          "batch_refuses batch_interrupted")

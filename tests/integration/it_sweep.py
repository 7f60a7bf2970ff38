"""Sweeps (tools/exp/sweep.py, make sweep): a grid of scenarios x seeds x parameters in one process per
run, over the local cores and on a Dask cluster of two workers started here; the table, the rerun that
skips what is done, a worker killed mid-sweep whose runs are redone, and what is refused before a start."""
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import time

from itest import ROOT, RUNS, check, scn

VENV = os.path.join(ROOT, "build", "venv", "bin")
SWEEP = os.path.join(ROOT, "tools", "exp", "sweep.py")
DEFAULT = os.path.join(ROOT, "scenarios", "default.yaml")


def sweep(*args, timeout=900):
    p = subprocess.run([os.path.join(VENV, "python"), SWEEP] + list(args), capture_output=True, text=True,
                       timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def table(out):
    path = os.path.join(out, "results.csv")
    return list(csv.DictReader(open(path, newline=""))) if os.path.exists(path) else []


def test_sweep_local():
    """default.yaml x seeds 1-2 x faults.slip_std 0, 0.02 on the local cores: 4 rows with verdict, metrics,
    truth hash and wall time; slip 0 is the default's own hash dac7ee9b83ef1995 for either seed; a rerun with a
    third seed runs only the 2 new runs; the summary counts them."""
    out = os.path.join(RUNS, "sweep-local")
    shutil.rmtree(out, ignore_errors=True)
    rc, so, se = sweep(DEFAULT, "--seeds", "1-2", "--set", "faults.slip_std=0,0.02", "--out", out, "--jobs", "2")
    rows = table(out)
    check(rc in (0, 1) and len(rows) == 4, "4 runs, 4 rows in results.csv (exit %d, %d rows) %s"
          % (rc, len(rows), se.strip()[-300:]))
    zero = [r for r in rows if r["params"] == "faults.slip_std=0"]
    check(len(zero) == 2 and all(r["truth_hash"] == "dac7ee9b83ef1995" and r["verdict"] == "ok" for r in zero),
          "slip 0: seeds 1 and 2 ok with the default's truth hash (%s)" % [(r["seed"], r["truth_hash"]) for r in zero])
    slip = [r for r in rows if r["params"] == "faults.slip_std=0.02"]
    check(len(slip) == 2 and len({r["truth_hash"] for r in slip}) == 2 and "dac7ee9b83ef1995" not in
          {r["truth_hash"] for r in slip}, "slip 0.02: two seeds, two other hashes (%s)" % [r["truth_hash"] for r in slip])
    check(all(r["verdict"] in ("ok", "failed") and float(r["wall_time_s"]) > 0 and float(r["sim_time_s"]) > 40
              and r["contacts"] != "" and float(r["min_separation_mm"]) > 1000 for r in rows),
          "every row has a verdict, wall time, simulated time, contacts and separation (%s)"
          % [(r["verdict"], r["wall_time_s"], r["sim_time_s"], r["min_separation_mm"]) for r in rows])
    rc, so, se = sweep(DEFAULT, "--seeds", "1-3", "--set", "faults.slip_std=0,0.02", "--out", out, "--jobs", "2")
    rows2 = table(out)
    check("4 already in" in so and "2 to run" in so and len(rows2) == 6 and len({r["key"] for r in rows2}) == 6,
          "a rerun with seed 3 added runs only its 2 runs: %d rows, %d keys (%s)"
          % (len(rows2), len({r["key"] for r in rows2}), (re.search(r"sweep: \d+ runs \(.*", so) or [so[:200]])[0]))
    s = json.load(open(os.path.join(out, "summary.json"))) if os.path.exists(os.path.join(out, "summary.json")) else {}
    check(s.get("runs") == 6 and sum(s.get("verdicts", {}).values()) == 6 and len(s.get("groups", [])) == 2,
          "summary.json: 6 runs in 2 groups (%s, %s)" % (s.get("runs"), s.get("verdicts")))
    test_sweep_local.hashes = {r["seed"]: r["truth_hash"] for r in rows2 if r["params"] == "faults.slip_std=0.02"}


def runs_of(pid):
    """The runs (tools/launch/run.py processes) pid's threads started (a Dask worker starts its tasks from a
    thread of its own, and has other children of its own)."""
    kids = []
    try:
        for tid in os.listdir("/proc/%d/task" % pid):
            with open("/proc/%d/task/%s/children" % (pid, tid)) as f:
                for kid in f.read().split():
                    try:
                        with open("/proc/%s/cmdline" % kid, "rb") as c:
                            if b"run.py" in c.read():
                                kids.append(int(kid))
                    except OSError:
                        pass
    except OSError:
        pass
    return kids


def test_sweep_dask():
    """The same grid (slip 0.02, seeds 1-6) on a Dask scheduler with two workers started here: worker a is
    killed (SIGKILL) while it runs a run; the sweep still ends with 6 rows, each once, every run it had
    redone on worker b (attempts 2), and the same truth hashes as the local sweep's."""
    dask = os.path.join(VENV, "dask")
    if not os.access(dask, os.X_OK):
        return check(False, "%s: Dask is in build/venv (tools/requirements.txt)" % dask)
    base = os.path.join(RUNS, "sweep-dask")
    shutil.rmtree(base, ignore_errors=True)
    os.makedirs(base)
    sfile = os.path.join(base, "scheduler.json")
    procs = {}
    logs = {}
    try:
        logs["scheduler"] = open(os.path.join(base, "scheduler.log"), "w")
        procs["scheduler"] = subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", "0",
                                               "--no-dashboard", "--scheduler-file", sfile],
                                              stdout=logs["scheduler"], stderr=subprocess.STDOUT)
        for _ in range(300):
            if os.path.exists(sfile) and os.path.getsize(sfile) > 0:
                break
            time.sleep(0.1)
        for w in ("a", "b"):
            logs[w] = open(os.path.join(base, "worker-%s.log" % w), "w")
            procs[w] = subprocess.Popen([dask, "worker", "--scheduler-file", sfile, "--nthreads", "1", "--no-nanny",
                                         "--no-dashboard", "--name", w, "--host", "127.0.0.1"],
                                        stdout=logs[w], stderr=subprocess.STDOUT)
        addr = {}
        for _ in range(600):
            for w in ("a", "b"):
                m = re.search(r"Start worker at:\s+(tcp://\S+)", open(os.path.join(base, "worker-%s.log" % w)).read())
                if m:
                    addr[w] = m.group(1)
            if len(addr) == 2:
                break
            time.sleep(0.1)
        check(len(addr) == 2, "two workers up: %s" % addr)
        out = os.path.join(base, "sweep")
        sw = subprocess.Popen([os.path.join(VENV, "python"), SWEEP, DEFAULT, "--seeds", "1-6", "--set",
                               "faults.slip_std=0.02", "--out", out, "--scheduler", sfile],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        killed_runs = []
        for _ in range(1200):   # kill worker a while a run of it is in progress (run.py its child)
            kids = runs_of(procs["a"].pid)
            if kids:
                procs["a"].send_signal(signal.SIGKILL)
                procs["a"].wait()
                killed_runs = kids
                break
            time.sleep(0.05)
        check(killed_runs != [], "worker a killed while it ran a run (its child %s)" % killed_runs)
        for pid in killed_runs:   # the run it left behind, orphaned: not part of the sweep any more
            try:
                os.killpg(pid, signal.SIGKILL) if os.getpgid(pid) == pid else os.kill(pid, signal.SIGKILL)
            except OSError:
                pass
        so, se = sw.communicate(timeout=900)
        rows = table(out)
        check(sw.returncode in (0, 1) and len(rows) == 6 and len({r["key"] for r in rows}) == 6 and
              all(r["verdict"] in ("ok", "failed") for r in rows),
              "the sweep ends with 6 rows, each run once, each a verdict (exit %d, %s) %s"
              % (sw.returncode, [r["verdict"] for r in rows], se.strip()[-300:]))
        redone = [r for r in rows if int(r["attempts"] or 0) >= 2]
        check(redone and all(r["worker"] == addr.get("b") for r in redone) and
              re.search(r"1 attempt\(s\) lost with their worker \(started on (%s|a worker that died before saying so)"
                        r"\), redone on %s" % (re.escape(addr.get("a", "?")), re.escape(addr.get("b", "?"))), so),
              "the killed worker's run(s) redone on b: %s" % [(r["seed"], r["attempts"], r["worker"]) for r in redone])
        local = getattr(test_sweep_local, "hashes", None)
        if local is None:   # run alone: the local cores' hashes of the same runs first
            ref = os.path.join(base, "local")
            sweep(DEFAULT, "--seeds", "1-3", "--set", "faults.slip_std=0.02", "--out", ref, "--jobs", "2")
            local = {r["seed"]: r["truth_hash"] for r in table(ref)}
        same = {r["seed"]: r["truth_hash"] for r in rows if r["seed"] in local}
        check(local and same == {k: v for k, v in local.items() if k in same} and len(same) == 3,
              "seeds 1-3 on Dask hash as on the local cores: %s" % same)
    finally:
        for name, p in procs.items():
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(10)
                except subprocess.TimeoutExpired:
                    p.kill()
        for f in logs.values():
            f.close()


def test_sweep_refuses():
    """Refused before any run starts, exit 2 with the reason: a grid scenario with a robot on its AVR image
    (named), paper 003's Wi-Fi chain (robots behind the MQTT bridge, named), a --set key the loader refuses,
    a bad --seeds; no run folder made."""
    out = os.path.join(RUNS, "sweep-refused")
    shutil.rmtree(out, ignore_errors=True)
    cases = [([scn("avr_square")], "robot R01 runs its AVR image"),
             ([os.path.join(ROOT, "scenarios", "paper003_drill_mqtt.yaml")], "robot R01"),
             ([DEFAULT, "--set", "radio.range_mm=-5"], "radio.range_mm"),
             ([DEFAULT, "--seeds", "3-1"], "--seeds: '3-1'")]
    for argv, says in cases:
        rc, so, se = sweep(*argv, "--out", out, timeout=120)
        check(rc == 2 and says in se, "%s: exit 2 naming '%s' (exit %d: %s)"
              % (" ".join(os.path.basename(x) for x in argv), says, rc, se.strip()[-200:]))
    runs = os.path.join(out, "runs")
    check(not os.path.isdir(runs) or not os.listdir(runs), "no run started for a refused sweep")


TESTS = [test_sweep_local, test_sweep_dask, test_sweep_refuses]

if __name__ == "__main__":
    print("usage: it_sweep is a module of tests/integration/run_all.py: run_all.py sweep_local sweep_dask "
          "sweep_refuses")

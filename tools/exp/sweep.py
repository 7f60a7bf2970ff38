#!/usr/bin/env python3
"""A sweep: a grid of scenarios x seeds x parameters, every run in one process (the batch mode,
tools/launch/run.py --in-process), over the local cores or on a Dask cluster (make sweep).

    tools/exp/sweep.py SCENARIO.yaml [SCENARIO.yaml ...] [--seeds 1-20] [--set KEY=V1,V2 ...]
                       [--out DIR] [--jobs N] [--scheduler ADDRESS] [--keep-logs] [--timeout S]

The grid is every scenario given, times every seed of --seeds (a list and ranges: 1-20,25),
times every combination of the --set values. A --set KEY is a dotted path into the scenario
(radio.loss_probability, leader_follower.k_per_s, physics.engine, duration_s ...); each value
is read as YAML (0.05, true, kinematic). A run's scenario with --set values is written into
DIR/scenarios/ (the scenario's robot models linked beside it); without, it is the file itself.

Each run is tools/launch/run.py FILE --in-process --seed S (no bus.lcmlog unless --keep-logs),
its run folder under DIR/runs/. Its row in DIR/results.csv: the run's key, scenario, seed,
parameters, verdict (the run's result: ok / failed / interrupted, or error with the reason),
end reason, simulated time, ticks, contacts, minimum separation, the worst end error and
odometry error over the robots, the truth hash, the run's wall time and real-time factor, the
worker that ran it, its attempts (1 + the times a worker died holding it) and the run folder.
Rows are written as runs end, so a rerun of the same
command (the same DIR) skips every run that has a row and runs only the rest. DIR/summary.txt
(and summary.json): per scenario and parameters, the verdicts, the metrics' ranges, how many
truth hashes; the sweep's wall time.

Where the runs go:
  default          a pool of --jobs run processes on this machine (default: every core)
  --scheduler A    a Dask distributed scheduler (tcp://host:8786, or a scheduler file
                   written by `dask scheduler --scheduler-file F`): each run is a task, placed
                   by Dask on its workers. Every worker needs this checkout, built, at the same
                   path (the task runs ROOT/tools/launch/run.py); the results come back to this
                   process, which writes the table. A worker that dies takes its runs in progress
                   with it: the scheduler gives them to the other workers (Dask's own retry of a
                   lost worker's tasks), so no result is lost; the table counts them (attempts).

Before any run starts, every scenario of the grid (with its parameters) is asked of the batch
runner (build/bin/batch --check): one it cannot run in one process (a robot on its AVR image
under simavr or behind a bridge, the camera) is refused, naming the robot, exit 2; so is a
--set KEY that the scenario loader refuses, naming it.

Exit status: 0 every run ok, 1 a run failed or could not run, 2 bad arguments or a grid
scenario refused, 130 interrupted (the finished runs are in the table).
"""
import argparse
import csv
import hashlib
import itertools
import json
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.path.join(ROOT, "build", "bin")
COLUMNS = ["key", "scenario", "seed", "params", "verdict", "end_reason", "sim_time_s", "ticks", "contacts",
           "min_separation_mm", "max_end_error_mm", "max_odom_error_mm", "truth_hash", "wall_time_s",
           "realtime_factor", "worker", "attempts", "run_dir"]
METRICS = ["sim_time_s", "contacts", "min_separation_mm", "max_end_error_mm", "max_odom_error_mm",
           "wall_time_s", "realtime_factor"]


def fail(msg, code=2):
    print("sweep: " + msg, file=sys.stderr)
    sys.exit(code)


def parse_seeds(text):
    """'1-20,25' -> [1, ..., 20, 25]; exit 2 on anything else."""
    seeds = []
    for part in text.split(","):
        m = re.fullmatch(r"\s*(\d+)\s*(?:-\s*(\d+)\s*)?", part)
        if not m or (m.group(2) and int(m.group(2)) < int(m.group(1))):
            fail("--seeds: '%s' is not a seed or a range a-b (a <= b) in '%s'" % (part.strip(), text))
        seeds += range(int(m.group(1)), int(m.group(2) or m.group(1)) + 1)
    if len(set(seeds)) != len(seeds):
        fail("--seeds: '%s' names a seed twice" % text)
    return seeds


def parse_sets(items):
    """['radio.loss_probability=0,0.05'] -> [('radio.loss_probability', [0, 0.05])]."""
    import yaml
    out = []
    for item in items:
        key, eq, vals = item.partition("=")
        if not eq or not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*", key) or not vals:
            fail("--set: '%s' is not KEY=V1[,V2 ...] (KEY a dotted scenario key, e.g. radio.loss_probability)" % item)
        if key in (k for k, _ in out):
            fail("--set: %s given twice" % key)
        if key == "seed":
            fail("--set: seed is the grid's own axis: give --seeds")
        try:
            out.append((key, [yaml.safe_load(v) for v in vals.split(",")]))
        except yaml.YAMLError as e:
            fail("--set %s: a value is not YAML: %s" % (key, str(e).splitlines()[0]))
    return out


def variant(src, params, folder):
    """The scenario src with params [(dotted key, value)] set, written into folder (its robot
    models linked beside it); src itself when there are none."""
    if not params:
        return src
    import yaml
    with open(src) as f:
        doc = yaml.safe_load(f)
    for key, val in params:
        node, parts = doc, key.split(".")
        for p in parts[:-1]:
            if not isinstance(node.get(p, {}), dict):
                fail("--set %s: %s in %s is not a mapping" % (key, p, src))
            node = node.setdefault(p, {})
        node[parts[-1]] = val
    text = yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, width=1000)
    tag = hashlib.sha1((os.path.abspath(src) + "\0" + text).encode()).hexdigest()[:10]
    sub = os.path.join(folder, hashlib.sha1(os.path.dirname(os.path.abspath(src)).encode()).hexdigest()[:8])
    os.makedirs(sub, exist_ok=True)
    models = os.path.join(os.path.dirname(os.path.abspath(src)), "models")
    if os.path.isdir(models) and not os.path.lexists(os.path.join(sub, "models")):
        os.symlink(models, os.path.join(sub, "models"))
    path = os.path.join(sub, "%s-%s.yaml" % (os.path.splitext(os.path.basename(src))[0], tag))
    with open(path, "w") as f:
        f.write("# %s with %s (tools/exp/sweep.py)\n" % (os.path.relpath(src, ROOT),
                                                        ", ".join("%s: %s" % kv for kv in params)) + text)
    return path


def run_key(scenario, seed, params):
    """A run's identity in the table: its scenario (as named), seed and parameters."""
    return hashlib.sha1(json.dumps([scenario, seed, params], sort_keys=True).encode()).hexdigest()[:16]


def one_run(spec):
    """Run one grid point (on this machine or a Dask worker): tools/launch/run.py --in-process;
    returns its row (a dict of COLUMNS but attempts). Never raises for a run's own failure."""
    import json as _json
    import os as _os
    import re as _re
    import socket as _socket
    import subprocess as _subprocess
    import sys as _sys
    import time as _time
    worker = _socket.gethostname()
    try:   # on a Dask worker: its address, and a record that it started this run (the retries)
        from distributed import get_worker
        w = get_worker()
        worker = w.address
        w.log_event("sweep-start", {"key": spec["key"], "worker": worker})
    except (ImportError, ValueError):
        pass
    root = spec["root"]
    argv = [_sys.executable, _os.path.join(root, "tools", "launch", "run.py"), spec["path"], "--in-process",
            "--seed", str(spec["seed"]), "--quiet", "--no-plots", "--runs-dir", spec["runs_dir"]]
    argv += [] if spec["keep_logs"] else ["--no-log"]
    row = {"key": spec["key"], "scenario": spec["scenario"], "seed": spec["seed"], "params": spec["params_text"],
           "worker": worker}
    t0 = _time.monotonic()
    try:
        p = _subprocess.run(argv, capture_output=True, text=True, timeout=spec["timeout"])
        out, err, rc = p.stdout, p.stderr, p.returncode
    except _subprocess.TimeoutExpired as e:
        out, err, rc = (e.stdout or b"").decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or ""), \
            "timed out after %g s" % spec["timeout"], None
    row["wall_time_s"] = round(_time.monotonic() - t0, 3)
    m = _re.search(r"^run folder: (.*)$", out, _re.M)
    run_dir = _os.path.abspath(m.group(1)) if m else ""
    row["run_dir"] = run_dir
    s = None
    if run_dir and _os.path.exists(_os.path.join(run_dir, "summary.json")):
        with open(_os.path.join(run_dir, "summary.json")) as f:
            s = _json.load(f)
    if not s or rc not in (0, 1):
        why = err.strip().splitlines()[-1] if err.strip() else "exit %s, no summary.json" % rc
        row.update(verdict="error", end_reason=why[:200])
        return row
    v = s.get("validator") or {}
    robots = s.get("robots") or []
    row.update(verdict=s.get("result"), end_reason=s.get("end_reason"), sim_time_s=s.get("sim_time_s"),
               ticks=s.get("ticks"), truth_hash=s.get("truth_hash"), realtime_factor=s.get("realtime_factor"),
               contacts=sum(v.get(k) or 0 for k in ("robot_robot_contacts", "robot_wall_contacts",
                                                    "robot_obstacle_contacts")),
               min_separation_mm=v.get("min_separation_mm"),
               max_end_error_mm=max((r.get("end_error_mm") or 0 for r in robots), default=None),
               max_odom_error_mm=max((r.get("odom_error_mm") or 0 for r in robots), default=None))
    return row


def read_table(path):
    """The rows of a finished (or partial) sweep's results.csv, by key."""
    if not os.path.exists(path):
        return {}
    with open(path, newline="") as f:
        r = csv.DictReader(f)
        if r.fieldnames != COLUMNS:
            fail("%s is not a sweep's table (columns %s): give another --out" % (path, r.fieldnames))
        return {row["key"]: row for row in r}


class Table:
    """DIR/results.csv, a row appended and flushed as each run ends (a rerun skips them)."""
    def __init__(self, path):
        self.done = read_table(path)
        new = not os.path.exists(path)
        self.f = open(path, "a", newline="")
        self.w = csv.DictWriter(self.f, COLUMNS)
        if new:
            self.w.writeheader()
            self.f.flush()

    def add(self, row):
        row = {k: ("" if row.get(k) is None else row.get(k)) for k in COLUMNS}
        self.w.writerow(row)
        self.f.flush()
        os.fsync(self.f.fileno())
        self.done[row["key"]] = {k: str(v) for k, v in row.items()}


def check_grid(specs):
    """Every distinct scenario of the grid asked of the batch runner before any run: exit 2 naming
    what it cannot run in one process (a robot on simavr or behind a bridge, the camera) or a bad key."""
    batch = os.path.join(BIN, "batch")
    if not os.access(batch, os.X_OK):
        fail("%s is missing: run make build" % batch)
    for path in sorted({s["path"] for s in specs}):
        p = subprocess.run([batch, "--check", "--scenario", path], capture_output=True, text=True)
        if p.returncode != 0:
            what = next((s for s in specs if s["path"] == path), {})
            lines = p.stderr.strip().replace("batch: ", "", 1)
            fail("%s%s: refused by the batch runner, no run started:\n  %s" % (
                what.get("scenario"), " with " + what["params_text"] if what.get("params_text") else "", lines))


def summary(rows, wall_s, out):
    """DIR/summary.txt and summary.json: per scenario and parameters, verdicts and metric ranges."""
    groups = {}
    for r in rows:
        groups.setdefault((r["scenario"], r["params"]), []).append(r)
    doc = {"runs": len(rows), "wall_time_s": round(wall_s, 1), "verdicts": {}, "groups": []}
    for r in rows:
        doc["verdicts"][r["verdict"]] = doc["verdicts"].get(r["verdict"], 0) + 1
    lines = ["sweep: %d runs, %s; this invocation's wall time %.1f s" % (
        len(rows), ", ".join("%d %s" % (n, v) for v, n in sorted(doc["verdicts"].items())), wall_s)]
    for (scn, params), rs in sorted(groups.items()):
        g = {"scenario": scn, "params": params, "runs": len(rs), "verdicts": {},
             "truth_hashes": len({r["truth_hash"] for r in rs if r["truth_hash"]}), "metrics": {}}
        for r in rs:
            g["verdicts"][r["verdict"]] = g["verdicts"].get(r["verdict"], 0) + 1
        cells = []
        for m in METRICS:
            vals = [float(r[m]) for r in rs if r.get(m) not in (None, "")]
            if vals:
                g["metrics"][m] = {"min": min(vals), "mean": sum(vals) / len(vals), "max": max(vals)}
                cells.append("%s %.4g..%.4g (mean %.4g)" % (m, min(vals), max(vals), sum(vals) / len(vals)))
        doc["groups"].append(g)
        lines.append("  %s%s: %d runs (%s), %d truth hash(es); %s" % (
            scn, " [%s]" % params if params else "", len(rs),
            ", ".join("%d %s" % (n, v) for v, n in sorted(g["verdicts"].items())), g["truth_hashes"],
            "; ".join(cells)))
    with open(os.path.join(out, "summary.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(doc, f, indent=1)
    return lines


def run_local(todo, jobs, table, progress):
    import concurrent.futures
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futs = [pool.submit(one_run, s) for s in todo]
        try:
            for fut in concurrent.futures.as_completed(futs):
                row = fut.result()
                row["attempts"] = 1
                table.add(row)
                progress(row)
        except KeyboardInterrupt:
            for fut in futs:
                fut.cancel()
            raise


def lost_workers(dask_scheduler, key):
    """On the scheduler: how many times the task's worker died while it ran it."""
    ts = dask_scheduler.tasks.get(key)
    return ts.suspicious if ts is not None else 0


def run_dask(todo, address, table, progress):
    try:
        from distributed import Client, as_completed
    except ImportError:
        fail("--scheduler needs Dask's distributed in build/venv (make build/venv/.ok installs "
             "tools/requirements.txt)")
    kw = {"scheduler_file": address} if os.path.isfile(address) else {"address": address}
    try:
        client = Client(timeout=30, **kw)
    except (OSError, TimeoutError) as e:
        fail("--scheduler %s: no Dask scheduler there (%s)" % (address, e))
    n = len(client.scheduler_info().get("workers", {}))
    print("sweep: Dask scheduler %s, %d worker(s)" % (client.scheduler.address, n), flush=True)
    try:
        futs = [client.submit(one_run, s, key="sweep-run-" + s["key"], pure=False) for s in todo]
        for fut in as_completed(futs):
            row = fut.result()
            # the scheduler's own count of the workers that died while they ran it (TaskState.suspicious);
            # the workers' start records name them when they reached the scheduler before the worker died
            lost = client.run_on_scheduler(lost_workers, key=fut.key)
            starts = [e["worker"] for _, e in client.get_events("sweep-start") if e.get("key") == row["key"]]
            row["attempts"] = 1 + lost
            table.add(row)
            progress(row)
            if lost:
                print("sweep: %s seed %s: %d attempt(s) lost with their worker (started on %s), redone on %s" % (
                    row["scenario"], row["seed"], lost, ", ".join(starts[:-1]) or "a worker that died before "
                    "saying so", row["worker"]), flush=True)
    finally:
        client.close()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0], epilog=__doc__.split("\n", 2)[2],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenarios", nargs="+", help="scenario files (the grid's first axis)")
    ap.add_argument("--seeds", default="1", help="seeds: a list and ranges, e.g. 1-20,25 (default 1)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=V1,V2",
                    help="a parameter axis: dotted scenario key and its values (repeatable)")
    ap.add_argument("--out", help="the sweep's folder (default runs/sweep-<time>); a rerun with the same "
                                  "folder skips the runs already in its results.csv")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="runs at once on this machine "
                                                                          "(default: every core, %(default)s)")
    ap.add_argument("--scheduler", metavar="ADDRESS", help="run on this Dask scheduler (tcp://host:port or a "
                                                           "scheduler file) instead of this machine's cores")
    ap.add_argument("--keep-logs", action="store_true", help="keep each run's bus.lcmlog (default: none)")
    ap.add_argument("--timeout", type=float, default=3600, help="wall seconds a run may take (default 3600)")
    a = ap.parse_args()
    if a.jobs < 1:
        fail("--jobs %d: at least 1" % a.jobs)
    seeds = parse_seeds(a.seeds)
    sets = parse_sets(a.set)
    for path in a.scenarios:
        if not os.path.isfile(path):
            fail("%s: no such scenario file" % path)
    out = os.path.abspath(a.out or os.path.join(ROOT, "runs", time.strftime("sweep-%Y%m%d-%H%M%S")))
    os.makedirs(os.path.join(out, "runs"), exist_ok=True)
    combos = [list(zip([k for k, _ in sets], vals)) for vals in itertools.product(*[v for _, v in sets])]
    specs = []
    for path in a.scenarios:
        name = os.path.relpath(os.path.abspath(path), ROOT) if os.path.abspath(path).startswith(ROOT + os.sep) \
            else os.path.abspath(path)
        for params in combos:
            vpath = variant(os.path.abspath(path), params, os.path.join(out, "scenarios"))
            text = " ".join("%s=%s" % (k, json.dumps(v)) for k, v in params)
            for seed in seeds:
                specs.append({"key": run_key(name, seed, text), "scenario": name, "seed": seed, "path": vpath,
                              "params_text": text, "root": ROOT, "runs_dir": os.path.join(out, "runs"),
                              "keep_logs": a.keep_logs, "timeout": a.timeout})
    check_grid(specs)
    table = Table(os.path.join(out, "results.csv"))
    todo = [s for s in specs if s["key"] not in table.done]
    print("sweep: %d runs (%d scenario(s) x %d seed(s) x %d parameter set(s)); %d already in %s, %d to run %s"
          % (len(specs), len(a.scenarios), len(seeds), len(combos), len(specs) - len(todo),
             os.path.relpath(os.path.join(out, "results.csv")), len(todo),
             "on the Dask scheduler %s" % a.scheduler if a.scheduler else "on %d local job(s)" % a.jobs), flush=True)
    t0 = time.monotonic()
    count = [0]

    def progress(row):
        count[0] += 1
        print("  [%d/%d] %s seed %s%s: %s, %s s simulated, hash %s, %.1f s wall (%s)" % (
            count[0], len(todo), row["scenario"], row["seed"], " [%s]" % row["params"] if row["params"] else "",
            row["verdict"], row.get("sim_time_s", "-"), row.get("truth_hash") or "-", row["wall_time_s"],
            row["worker"] if a.scheduler else row.get("end_reason", "")), flush=True)
    code = 0
    try:
        if todo:
            (run_dask(todo, a.scheduler, table, progress) if a.scheduler else run_local(todo, a.jobs, table, progress))
    except KeyboardInterrupt:
        print("sweep: interrupted; the finished runs are in the table (rerun the same command to go on)",
              file=sys.stderr)
        code = 130
    rows = [table.done[s["key"]] for s in specs if s["key"] in table.done]
    for line in summary(rows, time.monotonic() - t0, out):
        print(line)
    print("table: %s\nsummary: %s" % (os.path.join(out, "results.csv"), os.path.join(out, "summary.txt")))
    if code:
        return code
    return 0 if all(r["verdict"] == "ok" for r in rows) and len(rows) == len(specs) else 1


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Launcher: run one scenario with every process it needs, and record it.

    tools/launch/run.py SCENARIO [--speed max|FACTOR] [--duration S] [--seed N]
                 [--runs-dir DIR] [--quiet] [--lcm-url URL] [--in-process [--no-log]]

It checks its flags and validates the scenario first (exit 2 with a clear
message, file:line: field: message for the scenario, before any run folder
is made or process starts), makes runs/<time>-<name>/ (never shared: an
atomic mkdir, with a -2, -3 ... suffix when two runs start in one second)
holding the scenario as run (scenario.yaml, overrides applied), the whole
bus recorded by lcm-logger (bus.lcmlog), bus.url, every process's stderr
(stderr.txt) and summary.json, then starts the logger, the robot processes,
the command center, the camera if any and the arena.

Each run has a bus of its own (UDP multicast, ttl=0: this host only): a
random group and port, the port reserved by a bound socket held for the
whole run, so runs started together never share one. Its URL is printed,
written to bus.url and summary.json; `make spy` finds it there. --lcm-url
runs on a given bus instead. Each run also has a random 64-bit run id,
passed to every process as FTB_RUN_ID and carried by every lockstep message.

Whatever happens to the launcher, no process of the run outlives it: every
child gets PR_SET_PDEATHSIG, and SIGINT, SIGTERM, SIGHUP and SIGQUIT stop
the run as Ctrl-C does. summary.json is written for every run that
started: by the arena, or by the launcher from what it knows if the arena
could not.

With --in-process the whole run is one process instead (build/bin/batch,
sim/batch/main.c): the arena's engine, every robot's firmware and the
command center stepped in turn with no bus in between, for experiments and
sweeps. The run folder is the same (summary.json with the same fields and
truth hash, bus.lcmlog written from inside the process unless --no-log,
stderr.txt, plots); a scenario it cannot run (a robot on its AVR image or
behind a bridge, the camera) is refused before the folder is made, naming
it (exit 2).

Exit status: 0 ok, 1 run failed (a process died or stalled, or
the run's result is not ok), 2 bad input, 130 interrupted. The last line
printed names the run folder.
"""
import argparse
import ctypes
import datetime
import errno
import json
import math
import os
import random
import re
import shlex
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

import busauth  # noqa: E402  (tools/launch/busauth.py: the run key)
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "log"))
import lcmlog  # noqa: E402  (tools/log/lcmlog.py)
import broker as mqtt_broker  # noqa: E402  (tools/launch/broker.py)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.path.join(ROOT, "build", "bin")
LOGGER_SHIM = os.path.join(ROOT, "build", "lib", "liblogger_unbounded.so")
# CPU placement. Lockstep is a ping-pong of small UDP messages between the
# processes of a run; on this 2-core VM it goes faster on one core than
# spread over two (cross-core wakeups cost more than they gain), and
# lcm-logger, which takes every message of the bus, then has a core of its
# own and never holds the lockstep up. So the lockstep processes share all
# CPUs but the last, and the logger gets the last. FTB_PIN=none
# turns this off. (Measured on this machine: 3 robots at SPEED=max, 34x
# spread over both cores, 75-95x split.)
# The camera (sim/camera) is the exception: it acks its tick at once and
# renders and tracks the frame afterwards, while the lockstep goes on, so
# it runs on the logger's CPU, where that work overlaps the lockstep's
# instead of adding to it. lcm-logger still takes every message: its queue
# limit is lifted (common/shim/logger_unbounded.c) and the kernel buffers what
# arrives while the camera has the CPU (summary.json log_ticks_recorded
# shows it: ticks + 3).
_cpus = sorted(os.sched_getaffinity(0))
if os.environ.get("FTB_PIN", "split") == "split" and len(_cpus) >= 2:
    SIM_CPUS, LOGGER_CPUS = set(_cpus[:-1]), {_cpus[-1]}
else:
    SIM_CPUS = LOGGER_CPUS = None


def fail(msg, code):
    print("run: " + msg, file=sys.stderr)
    sys.exit(code)


def scenario_info(path, shown=None):
    """Validate with the same C loader the processes use; return its info.
    shown: the name its errors give the file (a temporary copy's)."""
    p = subprocess.run([os.path.join(BIN, "scenario-check"), "--info", path],
                       capture_output=True, text=True)
    if p.returncode != 0:
        sys.stderr.write(p.stderr.replace(path, shown) if shown else p.stderr)
        sys.exit(2)
    info = dict(line.split("=", 1) for line in p.stdout.splitlines() if "=" in line)
    info["robots"] = [int(x) for x in info["robots"].split()]
    # robots on their AVR image: id -> (target, board, its modes: "formation,lf", "" none)
    info["avr"] = {int(i): (t, b, m) for i, t, b, m in (x.split(":") for x in info.get("firmware", "").split())}
    info["mqtt"] = [int(x) for x in info.get("mqtt", "").split()]   # behind a relay and the broker
    return info


def build_avr_images(info, scenario):
    """make firmware for each AVR robot of the scenario, with its robot number
    and the scenario's status and broadcast periods; returns id -> (elf, board
    header). The build prints nothing unless it fails (exit 2, its output)."""
    images = {}
    for rid, (target, board, modes) in sorted(info["avr"].items()):
        args = ["make", "--no-print-directory", "-C", ROOT, "TARGET=" + target, "ROBOT_ID=%d" % rid, "ROBOT_MODES=" + modes,
                "STATUS_MS=" + info["status_period_ms"], "RADIO_MS=" + info["radio_period_ms"]]
        start = {int(x.split(":")[0]): x.split(":")[1:] for x in info["starts"].split()}[rid]
        if info.get("grid"):   # a grid robot stands on its known start cell, in the scenario's grid
            args += ["GRID=" + info["grid"], "START=" + " ".join(start)]
        elif rid in [int(x) for x in (info.get("formation", "") + " " + info.get("lf", "")).split()]:
            args += ["START=" + " ".join(start)]   # paper 000's and 001/004's robots start on their known poses
        args += ["BOARD=" + board] if board else []
        # the robot this scenario describes (robot_model, calibration): built in, never another one
        args += ["PROFILE=" + os.path.abspath(scenario)]
        p = subprocess.run(args + ["firmware"], capture_output=True, text=True)
        where = subprocess.run(args + ["-s", "avr-print-image"], capture_output=True, text=True)
        if p.returncode != 0 or where.returncode != 0:
            sys.stderr.write(p.stdout[-2000:] + p.stderr[-2000:] + where.stderr)
            fail("%s: robot %d (firmware: %s%s): its AVR image does not build"
                 % (scenario, rid, target, ", board: " + board if board else ""), 2)
        elf, header = (os.path.join(ROOT, x) for x in where.stdout.split()[:2])
        images[rid] = (elf, header)
    return images


KINEMATIC = "physics: {engine: kinematic}   # --kinematic on the command line: the arena's kinematic engine\n"


def scenario_as_run(text, seed, duration, scenario_dir=".", kinematic=False):
    """The scenario text with the command-line overrides written in, and a
    named robot model (robot_model: p3dx, from models/p3dx.yaml next to the
    scenario) written out, so the run folder's copy stands on its own;
    kinematic: its physics section (if any) replaced by the kinematic engine's."""
    if kinematic:
        text = re.sub(r"(?m)^physics:[^\n]*(\n[ \t]+[^\n]*)*\n?", "", text)
        text = text.rstrip("\n") + "\n" + KINEMATIC
    m = re.search(r"(?m)^robot_model:[ \t]*([a-z0-9_]+)[ \t]*(#[^\n]*)?$", text)
    model = os.path.join(scenario_dir, "models", m.group(1) + ".yaml") if m else None
    if model and os.path.isfile(model):
        with open(model, encoding="utf-8", errors="replace") as f:
            body = "".join("  " + line if line.strip() else line for line in f.read().splitlines(True))
        text = text[:m.start()] + "robot_model:   # %s, from models/%s.yaml\n%s" % (
            m.group(1), m.group(1), body.rstrip("\n")) + text[m.end():]
    # A duration asked for on the command line is the run's goal: the user cut
    # it short on purpose, so it is judged by reaching that time (the summary
    # says goal duration), not by tasks it was never given the time to finish.
    goal = "duration   # --duration on the command line" if duration is not None else None
    for key, val in (("seed", seed), ("duration_s", duration), ("goal", goal)):
        if val is None:
            continue
        text, n = re.subn(r"(?m)^%s:[^\n#]*(#[^\n]*)?" % key, "%s: %s " % (key, val), text, count=1)
        if n != 1:
            text += "\n%s: %s\n" % (key, val)
    return text


def make_run_dir(runs_dir, name):
    """runs_dir/<time>-<name>, or with a -2, -3 ... suffix: os.mkdir is atomic,
    so two runs started in the same second never get one folder."""
    try:
        os.makedirs(runs_dir, exist_ok=True)
    except OSError as e:
        fail("--runs-dir %s: %s" % (runs_dir, e.strerror or e), 2)
    stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
    base = os.path.join(runs_dir, "%s-%s" % (stamp, name))
    for n in range(1, 10000):
        path = base if n == 1 else "%s-%d" % (base, n)
        try:
            os.mkdir(path)
            return path
        except FileExistsError:
            continue
        except OSError as e:
            fail("cannot make a run folder %s: %s" % (path, e.strerror or e), 1 if e.errno == errno.ENOSPC else 2)
    fail("cannot make a run folder under %s: 10000 of %s-* exist" % (runs_dir, base), 2)


# A run whose MQTT broker died goes on this long [s] before it fails, so that
# its record shows every robot behind a relay stop (the relays cut the wheels
# after 0.5 s of silence, firmware/relay/relay.h).
BROKER_GRACE_S = 1.5

LCM_DEFAULT = "udpm://239.255.76.67:7667?ttl=0"


def reserve_private_bus():
    """A multicast group and UDP port of this run's own (ttl=0: this host only).

    Random group and port; the port is bound without SO_REUSEADDR, which
    fails while any other socket holds it, so a port in use (another run's,
    whose launcher holds it the same way, or anyone's) is never taken. Then
    SO_REUSEADDR is set on our socket so that LCM (which sets it too) can bind
    beside it. The socket is kept for the whole run (never read: its receive
    buffer is the smallest) and returned with the URL."""
    rng = random.SystemRandom()
    for _ in range(200):
        port = rng.randrange(20000, 60000)
        group = "239.255.%d.%d" % (rng.randrange(1, 255), rng.randrange(1, 255))
        if group == "239.255.76.67":
            continue
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1)
            s.bind(("0.0.0.0", port))
        except OSError:
            s.close()
            continue
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        return "udpm://%s:%d?ttl=0" % (group, port), s
    fail("no free UDP port for a private bus after 200 tries", 1)


def new_run_id():
    """A random signed 64-bit run id, never 0 (0 means "no launcher")."""
    while True:
        v = random.SystemRandom().getrandbits(64)
        v = v - (1 << 64) if v >= 1 << 63 else v
        if v:
            return v


_libc = ctypes.CDLL(None, use_errno=True)
PR_SET_PDEATHSIG = 1


def child_setup(cpus, death_signal, launcher_pid):
    """Runs in each child between fork and exec (survives the exec): die with
    the launcher, whatever kills it; then the CPU placement."""
    def setup():
        _libc.prctl(PR_SET_PDEATHSIG, int(death_signal), 0, 0, 0)
        if os.getppid() != launcher_pid:    # the launcher died before prctl()
            os._exit(1)
        if cpus:
            os.sched_setaffinity(0, cpus)
    return setup


# a process's count of the bad messages it dropped, said at its exit (common/bus.c bus_bad_print_totals)
BAD_TOTAL = re.compile(r"^([\w-]+): bad messages: (\S+) (\d+) \(last: ")


class Procs:
    """The run's processes; kill_all() leaves none behind."""

    def __init__(self, stderr_log):
        self.procs = []          # (name, Popen)
        self.stderr_log = stderr_log     # every child's stderr, also copied to ours
        self.last_lines = {}     # name -> the last stderr lines of that process
        self.bad = {}            # who -> {channel: count}: the "who: bad messages: CH N" totals said at exit
        self.readers = []
        self.lock = threading.Lock()

    def start(self, name, argv, cpus=None, death_signal=signal.SIGTERM, **kw):
        """Start argv in a session of its own (Ctrl-C on the terminal reaches
        only the launcher). Its stderr goes through us unless given."""
        capture = "stderr" not in kw
        if capture:
            kw["stderr"] = subprocess.PIPE
        p = subprocess.Popen(argv, start_new_session=True,
                             preexec_fn=child_setup(cpus, death_signal, os.getpid()), **kw)
        self.procs.append((name, p))
        if capture:
            t = threading.Thread(target=self._copy_stderr, args=(name, p.stderr), daemon=True)
            t.start()
            self.readers.append(t)
        return p

    def _copy_stderr(self, name, pipe):
        for raw in iter(pipe.readline, b""):
            self.say(name, raw.decode("utf-8", "replace"))
        pipe.close()

    def say(self, name, line):
        """A line of process name's on our stderr and in stderr.txt."""
        with self.lock:
            sys.stderr.write(line)
            sys.stderr.flush()
            if self.stderr_log is not None:
                try:
                    self.stderr_log.write(line)
                    self.stderr_log.flush()
                except OSError as e:   # a full disk: said once, the terminal still gets it all
                    sys.stderr.write("run: stderr.txt: %s: the rest goes to the terminal only\n"
                                     % (e.strerror or e))
                    self.stderr_log = None
            self.last_lines.setdefault(name, []).append(line.rstrip("\n"))
            del self.last_lines[name][:-20]
            m = BAD_TOTAL.match(line)
            if m and m.group(1) != "arena":   # the arena's own are summary.json's bad_messages
                self.bad.setdefault(m.group(1), {})[m.group(2)] = int(m.group(3))

    def flush_stderr(self, timeout=2.0):
        for t in self.readers:
            t.join(timeout)

    def stall_reason(self):
        """The arena's own words for a stall or failure ("tick 12: no ack from R03 ..."), if it said one."""
        for line in reversed(self.last_lines.get("arena", [])):
            if "no ack from" in line or "stalled" in line or "failed" in line:
                return line.strip()
        return None

    def signal_all(self, sig, names=None):
        for name, p in self.procs:
            if p.poll() is None and (names is None or name in names):
                try:
                    os.killpg(p.pid, sig)
                except ProcessLookupError:
                    pass

    def wait_all(self, timeout, names=None):
        end = time.monotonic() + timeout
        for name, p in self.procs:
            if names is not None and name not in names:
                continue
            try:
                p.wait(max(0.0, end - time.monotonic()))
            except subprocess.TimeoutExpired:
                pass
        return all(p.poll() is not None for n, p in self.procs if names is None or n in names)

    def kill_all(self):
        workers = [n for n, _ in self.procs if n != "lcm-logger"]
        self.signal_all(signal.SIGTERM, workers)
        if not self.wait_all(2.0, workers):
            self.signal_all(signal.SIGKILL, workers)
            self.wait_all(2.0, workers)
        # The logger last, with SIGINT so that it flushes and closes the log.
        self.signal_all(signal.SIGINT, ["lcm-logger"])
        if not self.wait_all(5.0, ["lcm-logger"]):
            self.signal_all(signal.SIGKILL)
            self.wait_all(2.0)


def num(v, fmt, missing="n/a"):
    return fmt % v if isinstance(v, (int, float)) and not isinstance(v, bool) else missing


def print_summary(summary, out):
    """The summary as a few lines; any field may be missing or null (a
    summary written by the launcher, or a damaged one)."""
    s = summary
    robots = s.get("robots") or []
    reason = s.get("end_reason")
    if isinstance(reason, str) and reason.startswith("duration reached"):
        # a run cut by its duration names how much of its task lists was done, e.g. "duration reached, 2/8 tasks"
        done = [r.get("tasks_done") for r in robots]
        total = [r.get("tasks_total") for r in robots]
        if robots and all(isinstance(x, int) for x in done + total) and sum(total) > 0:
            reason = reason.replace("duration reached", "duration reached, %d/%d tasks" % (sum(done), sum(total)), 1)
    print("run %s: %s (%s): %s s simulated in %s s wall, %sx real time, seed %s, truth hash %s" % (
        s.get("scenario"), s.get("result"), reason, num(s.get("sim_time_s"), "%.2f"),
        num(s.get("wall_time_s"), "%.2f"), num(s.get("realtime_factor"), "%.0f"), s.get("seed"),
        s.get("truth_hash")), file=out)
    if robots:
        print("  robot  tasks    end error (mm, deg)   odometry error (mm, deg)", file=out)
    for r in robots:
        done, total = r.get("tasks_done"), r.get("tasks_total")
        beyond = ""   # tasks appended during the run (TASK_REQUEST): done beyond the scenario's list
        if isinstance(done, int) and isinstance(total, int) and done > total:
            done, beyond = total, "   (+%d requested during the run, done; the truth confirms the scenario's)" % (
                r["tasks_done"] - total)
        print("  R%02d   %3s/%-3s  %8s %7s           %8s %7s%s%s" % (
            r.get("id", 0), num(done, "%d", "?"), num(total, "%d", "?"),
            num(r.get("end_error_mm"), "%.1f"), num(r.get("end_error_deg"), "%.2f"),
            num(r.get("odom_error_mm"), "%.1f"), num(r.get("odom_error_deg"), "%.2f"),
            "   (tasks unfinished: end error is to the end of the whole list)"
            if isinstance(done, int) and isinstance(total, int) and done < total else "", beyond), file=out)
    elsewhere = s.get("bad_messages_elsewhere")
    if isinstance(elsewhere, dict) and elsewhere:
        print("  bad messages dropped beyond the arena's %s: %s" % (num(s.get("bad_messages"), "%d", "?"), ", ".join(
            "%s %s %s" % (who, ch, n) for who, chs in sorted(elsewhere.items()) if isinstance(chs, dict)
            for ch, n in sorted(chs.items()))), file=out)


_BARE_NONFINITE = re.compile(r"(?<=[:\[,\s])-?(?:nan|inf|infinity)(?=\s*[,\]}])", re.I)


def finite_or_none(v):
    """v with every NaN and infinity replaced by None (JSON null)."""
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, dict):
        return {k: finite_or_none(x) for k, x in v.items()}
    if isinstance(v, list):
        return [finite_or_none(x) for x in v]
    return v


def read_summary(path):
    """summary.json as a dict, or (None, why). A bare nan/inf (not JSON) is
    read as null, and said so; anything else unparsable is reported, never
    a crash of the launcher."""
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
    except OSError as e:
        return None, "cannot read %s: %s" % (path, e)
    try:
        return finite_or_none(json.loads(text)), None
    except ValueError as e:
        first = "%s is not valid JSON (%s)" % (os.path.basename(path), e)
    fixed, n = _BARE_NONFINITE.subn("null", text)
    try:
        v = json.loads(fixed)
    except ValueError:
        return None, first
    if not isinstance(v, dict):
        return None, first
    v = finite_or_none(v)
    v.setdefault("warnings", []).append("%s; read with %d nan/inf value(s) as null" % (first, n))
    return v, None


def proc_state(pid):
    """The state letter of a process (/proc/<pid>/stat: R, S, D, T stopped, t traced, Z), or None."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return None


def write_json(path, obj):
    """Write obj as strict JSON (NaN and infinity as null), atomically: to path.tmp, renamed over
    path when whole (a full disk leaves the old file, or none, never half of one)."""
    tmp = path + ".tmp"
    try:
        with open(tmp, "w") as f:
            json.dump(finite_or_none(obj), f, indent=2, allow_nan=False)
            f.write("\n")
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except OSError:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def check_flags(a):
    """Every flag checked before a run folder is made: exit 2 with what is wrong."""
    if a.speed not in (None, "max"):
        try:
            v = float(a.speed)
            if not (math.isfinite(v) and 0.01 <= v <= 1000):
                raise ValueError
        except ValueError:
            fail("--speed: '%s' is neither max nor a factor of real time in [0.01, 1000]" % a.speed, 2)
    if a.duration is not None:
        try:
            v = float(a.duration)
            if not (math.isfinite(v) and 0.01 <= v <= 86400):
                raise ValueError
        except ValueError:
            fail("--duration: '%s' is not a number of seconds in [0.01, 86400]" % a.duration, 2)
    if a.seed is not None:
        try:
            v = int(a.seed, 10)
            if not 0 <= v <= 4294967295:
                raise ValueError
        except ValueError:
            fail("--seed: '%s' is not an integer in [0, 4294967295]" % a.seed, 2)
    if a.robots_per_process is not None:
        try:
            v = int(a.robots_per_process, 10)
            if v < 0:
                raise ValueError
        except ValueError:
            fail("--robots-per-process: '%s' is not 0 (all robots in one process) or a positive "
                 "number of robots per process" % a.robots_per_process, 2)
    if a.robots_netns is not None and not os.path.exists(os.path.join("/run/netns", a.robots_netns)):
        fail("--robots-netns: no network namespace '%s' (tools/launch/netns_pair.sh up NAME makes two)"
             % a.robots_netns, 2)
    if os.path.exists(a.runs_dir) and not os.path.isdir(a.runs_dir):
        fail("--runs-dir %s: not a directory" % a.runs_dir, 2)
    if not 1 <= a.view_port <= 65535:
        fail("--view-port: %d is not a port in [1, 65535] (a taken one: the viewer takes the next free one)"
             % a.view_port, 2)
    if a.run_id is not None:
        try:
            v = int(a.run_id, 10)
            if not (-(1 << 63) <= v < (1 << 63)) or v == 0:
                raise ValueError
        except ValueError:
            fail("--run-id: '%s' is not a non-zero signed 64-bit integer" % a.run_id, 2)
    if not os.path.isfile(a.scenario):
        fail("%s: no such scenario file" % a.scenario if not os.path.exists(a.scenario)
             else "%s: not a regular file" % a.scenario, 2)




def launcher_summary(info, a, run_id, url, failure, wall_s):
    """What the launcher knows, when the arena wrote no summary.json."""
    return {"scenario": info.get("name"), "result": "failed", "end_reason": failure,
            "written_by": "launcher (the arena wrote no summary)",
            "seed": int(a.seed) if a.seed is not None else int(info.get("seed", 0)),
            "run_id": run_id, "bus_url": url, "wall_time_s": round(wall_s, 3),
            "sim_time_s": None, "realtime_factor": None, "truth_hash": None, "robots": []}


def check_in_process(a):
    """--in-process: the flags that need a bus refused, then the scenario asked of the batch
    runner itself (a robot on its AVR image, the camera: exit 2 naming it), before any folder."""
    if not os.path.exists(os.path.join(BIN, "batch")):
        fail("%s is missing: run make build" % os.path.join(BIN, "batch"), 2)
    for flag, given in (("--view", a.view), ("--lcm-url", a.lcm_url), ("--robots-per-process", a.robots_per_process),
                        ("--robots-netns", a.robots_netns), ("--no-robots", a.no_robots),
                        ("--avr-serial", a.avr_serial)):
        if given:
            fail("--in-process: %s needs the bus (processes); leave out one of the two" % flag, 2)
    if a.speed not in (None, "max"):
        fail("--in-process runs as fast as it goes: --speed %s needs the bus (leave out --in-process)" % a.speed, 2)
    p = subprocess.run([os.path.join(BIN, "batch"), "--check", "--scenario", a.scenario], capture_output=True,
                       text=True)
    if p.returncode != 0:
        sys.stderr.write(p.stderr.replace("batch: ", "run: --in-process: ", 1))
        sys.exit(2)


def run_in_process(a, info, run_dir, scn):
    """The whole run in one process (build/bin/batch, sim/batch/main.c): the same run folder,
    summary.json and truth hash as the processes on a bus; bus.lcmlog written from inside."""
    run_id = int(a.run_id) if a.run_id is not None else new_run_id()
    with open(os.path.join(run_dir, "run.id"), "w") as f:
        f.write("%d\n" % run_id)
    log = None if a.no_log else os.path.join(run_dir, "bus.lcmlog")
    argv = [os.path.join(BIN, "batch"), "--scenario", scn, "--summary", os.path.join(run_dir, "summary.json")]
    argv += (["--log", log] if log else []) + (["--quiet"] if a.quiet else [])
    env = dict(os.environ, FTB_RUN_ID=str(run_id))
    t_start = time.monotonic()
    failure, code, interrupted = None, 0, []
    with open(os.path.join(run_dir, "stderr.txt"), "w") as stderr_log:
        procs = Procs(stderr_log)
        def on_signal(sig, frame):   # the batch runner ends the tick, writes summary.json (interrupted)
            interrupted.append(sig)
            procs.signal_all(signal.SIGTERM)
        for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT):
            signal.signal(sig, on_signal)
        p = procs.start("batch", argv, env=env)
        rc = p.wait()
        procs.flush_stderr()
    if rc == 130 or interrupted:
        failure, code = "interrupted (%s)" % signal.Signals(interrupted[0] if interrupted else signal.SIGINT).name, 130
        print("run: %s" % failure, file=sys.stderr)
    elif rc in (0, 1, 10):      # the arena's own verdict is in summary.json (10: a firmware fault, failed)
        code = 0 if rc == 0 else 1
    else:
        failure, code = ("batch %s" % ("was killed by signal %d" % -rc if rc < 0 else "exited with status %d" % rc)), 1
        print("run: run failed: %s" % failure, file=sys.stderr)
    finish_run(a, info, run_dir, run_id, "in-process", log, failure, code, t_start, interrupted, procs=procs)


def finish_run(a, info, run_dir, run_id, url, log, failure, code, t_start, interrupted, broker=None, procs=None):
    """The run's record from what the arena wrote (or the launcher's own if it
    wrote none), its summary on stdout, the plots; exits with the run's status."""
    summary_path = os.path.join(run_dir, "summary.json")
    summary = None
    if os.path.exists(summary_path):
        summary, why = read_summary(summary_path)
        if summary is None:
            print("run: warning: %s; the launcher writes its own (the arena's is kept as "
                  "summary.arena.txt)" % why, file=sys.stderr)
            os.replace(summary_path, os.path.join(run_dir, "summary.arena.txt"))
            failure = failure or "the arena's summary.json is unreadable: %s" % why
            code = code or 1
        elif summary.get("warnings"):
            for w in summary["warnings"]:
                print("run: warning: %s" % w, file=sys.stderr)
    if summary is None:
        print("run: the arena wrote no summary.json; the launcher writes one from what it knows",
              file=sys.stderr)
        summary = launcher_summary(info, a, run_id, url, failure or "the arena wrote no summary",
                                   time.monotonic() - t_start)
        code = code or 1
    elif failure is not None and not failure.startswith("interrupted") and not (
            failure.startswith("arena ") and summary.get("result") != "ok"):
        # Another process failed, or the arena died without saying why: the record says so.
        summary["result"], summary["end_reason"] = "failed", failure
    summary["run_id"], summary["bus_url"] = run_id, url
    counts = os.path.join(run_dir, "mqtt", "counts.json")
    if os.path.exists(counts):   # the MQTT bridge's per-topic counts (docs/mqtt.md)
        try:
            with open(counts) as f:
                summary["mqtt"] = json.load(f)
            if broker is not None:   # publishes the broker's ACL refused, per login and topic
                summary["mqtt"]["acl_denied"] = broker.denied
        except (OSError, ValueError) as e:
            print("run: warning: %s: %s" % (counts, e), file=sys.stderr)
    summary["layout"] = "in-process" if a.in_process else "processes"
    if procs is not None and procs.bad:   # what the command center, robots and bridges dropped
        summary["bad_messages_elsewhere"] = procs.bad
    # Did lcm-logger keep up? Every tick, plus the end-of-run ticks.
    try:
        recorded = lcmlog.channel_counts(log).get("SIM_TICK", 0) if log else 0
    except (OSError, lcmlog.LogError) as e:
        print("run: warning: %s" % e, file=sys.stderr)
        recorded = 0
    summary["log_ticks_recorded"] = recorded
    if log and isinstance(summary.get("ticks"), int) and recorded < summary["ticks"]:
        print("run: warning: bus.lcmlog holds %d of the %d ticks: lcm-logger fell behind"
              % (recorded, summary["ticks"]), file=sys.stderr)
    disk_full = False
    try:
        write_json(summary_path, summary)
    except OSError as e:   # a full disk: one line, and the verdict is still printed below
        print("run: cannot write %s: %s" % (summary_path, e.strerror or e), file=sys.stderr)
        code, disk_full = code or 1, True
    print_summary(summary, sys.stdout)
    if code == 0 and summary.get("result") != "ok":
        code = 1
    try:
        os.unlink(os.path.join(run_dir, "launcher.pid"))
    except OSError:
        pass
    venv_py = os.path.join(ROOT, "build", "venv", "bin", "python")
    if not a.no_plots and log and os.path.exists(log) and not interrupted and not disk_full:
        if os.access(venv_py, os.X_OK):
            plot = subprocess.run([venv_py, os.path.join(ROOT, "tools", "log", "plot_run.py"), run_dir],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            if plot.returncode:   # its last line (a full disk: "OSError: ... No space left on device")
                last = (plot.stderr.strip().splitlines() or ["exit %d" % plot.returncode])[-1]
                print("run: no plots: %s" % last, file=sys.stderr)
            elif plot.stderr:
                sys.stderr.write(plot.stderr)
        else:
            print("run: no plots (build/venv is missing: make build/venv/.ok)", file=sys.stderr)
    print("run folder: %s" % os.path.relpath(run_dir, os.getcwd()))
    sys.exit(code)


def check_mqtt(a, info):
    """The flags and programs of a link: mqtt scenario; exit 2 before any folder. Returns
    --broker-restart as [T, GAP, state] or None."""
    restart = None
    if a.broker_restart is not None:
        try:
            t, gap = (float(x) for x in a.broker_restart.split(","))
            if not (0 < t < 86400 and 0 <= gap < 600):
                raise ValueError
        except ValueError:
            fail("--broker-restart: '%s' is not T,GAP (seconds, T > 0)" % a.broker_restart, 2)
        restart = [t, gap, "up"]
    if not info["mqtt"]:
        if restart:
            fail("--broker-restart: %s has no robot on link: mqtt (no broker)" % a.scenario, 2)
        return None
    if a.speed == "max" or a.in_process:
        fail("%s: robots on link: mqtt run on the wall clock (the relays, the broker and the bridge are the "
             "hardware side): give --speed 1 or another factor, not %s"
             % (a.scenario, "--in-process" if a.in_process else "--speed max"), 2)
    try:
        socket.inet_aton(a.mqtt_listen)
    except OSError:
        fail("--mqtt-listen: '%s' is not an IPv4 address" % a.mqtt_listen, 2)
    for prog in ("mosquitto", "mosquitto_passwd"):
        if not any(os.access(os.path.join(d, prog), os.X_OK) for d in
                   os.environ.get("PATH", "").split(os.pathsep) + ["/usr/sbin"]):
            fail("%s is missing: tools/launch/deps.sh installs mosquitto" % prog, 2)
    for b in ("relay", "mqtt-bridge", "avr-robot"):
        if not os.path.exists(os.path.join(BIN, b)):
            fail("%s is missing: run make build" % os.path.join(BIN, b), 2)
    return restart


def start_broker(procs, broker, env):
    """The run's Mosquitto, its log (stdout) read by broker.watch(), until it takes connections."""
    p = procs.start("mqtt-broker", broker.argv(), cpus=LOGGER_CPUS, env=env, stdout=subprocess.PIPE)
    broker.watch(p.stdout, lambda line: procs.say("mqtt-broker", line))
    broker.wait_ready(p)
    return p


def broker_restart(procs, broker, restart, t, env):
    """--broker-restart T,GAP: at T stop the broker (SIGTERM, out of the watched
    processes, so that it is not the run's failure), at T + GAP start it again."""
    at, gap, state = restart
    if state == "up" and t >= at:
        for i, (name, p) in enumerate(procs.procs):
            if name == "mqtt-broker" and p.poll() is None:
                del procs.procs[i]
                p.terminate()
                p.wait(5)
                print("run: --broker-restart: MQTT broker stopped at %.2f s" % t, file=sys.stderr, flush=True)
                break
        return [at, gap, "down"]
    if state == "down" and t >= at + gap:
        p = start_broker(procs, broker, env)
        print("run: --broker-restart: MQTT broker started again at %.2f s" % t, file=sys.stderr, flush=True)
        return None
    return restart


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario")
    ap.add_argument("--speed", help="max, or a factor of real time in [0.01, 1000] (default 1; --in-process: max)")
    ap.add_argument("--duration", help="override duration_s [s], in [0.01, 86400]; the run is then "
                                       "judged by reaching it (goal: duration)")
    ap.add_argument("--seed", help="override the master seed, in [0, 4294967295]")
    ap.add_argument("--runs-dir", default=os.path.join(ROOT, "runs"))
    ap.add_argument("--quiet", action="store_true", help="no live progress")
    ap.add_argument("--no-plots", action="store_true", help="skip path.png and error.png")
    ap.add_argument("--view", action="store_true",
                    help="serve the browser viewer of this run (tools/viewer) while it runs")
    ap.add_argument("--view-port", type=int, default=8765,
                    help="the viewer's port on 127.0.0.1 (default 8765; taken: the next free one, printed)")
    ap.add_argument("--lcm-url", help="run on this LCM URL instead of a private bus of its own "
                                      "(e.g. %s, LCM's default)" % LCM_DEFAULT)
    ap.add_argument("--robots-per-process", default=None, metavar="N",
                    help="robots hosted by each robot process (default 0: all in one, the fastest; "
                         "1: a process per robot, as on hardware)")
    ap.add_argument("--robots-netns", metavar="NAME",
                    help="start the robot processes in network namespace NAME (another host, made on this "
                         "one: tools/launch/netns_pair.sh; the bus then needs ttl=1, see docs/scale.md)")
    ap.add_argument("--no-robots", action="store_true",
                    help="start no robot process: print the commands that start them on the robots' "
                         "machine (within 10 s), for a run over several machines")
    ap.add_argument("--run-id", help="the run's id (default: a random one), for the other machines' processes")
    ap.add_argument("--avr-serial", action="store_true",
                    help="each AVR robot's UART on a pty, carried to the bus by build/bin/serial-bridge (the "
                         "cable path of a real robot; runs on the bridge's wall clock, so not reproducible)")
    ap.add_argument("--unsigned", action="store_true",
                    help="no run key: messages go unsigned and are taken unsigned (only to measure what "
                         "signing costs, make bench; anyone on the bus can then forge the run)")
    ap.add_argument("--mqtt-listen", default="127.0.0.1", metavar="ADDR",
                    help="the address the MQTT broker of a link: mqtt scenario listens on (default 127.0.0.1, "
                         "this host only; 0.0.0.0 for robots on a real Wi-Fi network)")
    ap.add_argument("--broker-restart", metavar="T,GAP",
                    help="fault test: stop the MQTT broker T s (wall) into the run and start it again GAP s "
                         "later, on the same port with the same logins")
    ap.add_argument("--in-process", action="store_true",
                    help="the whole run in one process (build/bin/batch): the arena's engine, every robot's "
                         "firmware and the command center with no bus in between; the same truth hash, much faster; "
                         "refused (exit 2) for a robot on its AVR image or behind a bridge, or the camera")
    ap.add_argument("--kinematic", action="store_true",
                    help="the arena's kinematic engine instead of ODE (physics: {engine: kinematic}, 1 ms steps, "
                         "written into the run's scenario.yaml): ideal unicycles, the same firmware, radio and "
                         "command center; refused (exit 2) for a scenario with pushable objects")
    ap.add_argument("--no-log", action="store_true", help="--in-process: write no bus.lcmlog (faster)")
    ap.add_argument("--private-bus", action="store_true",
                    help="(the default now; kept so that older commands still work)")
    a = ap.parse_args()
    check_flags(a)
    if a.in_process:
        check_in_process(a)
    if a.speed is None:
        a.speed = "max" if a.in_process else "1"
    for path in [os.path.join(BIN, t) for t in ("scenario-check", "arena", "robot", "cc")] + [LOGGER_SHIM]:
        if not os.path.exists(path):
            fail("%s is missing: run make build" % path, 2)

    info = scenario_info(a.scenario)
    if info["avr"] and not os.path.exists(os.path.join(BIN, "avr-robot")):
        fail("%s is missing: run make build" % os.path.join(BIN, "avr-robot"), 2)
    restart = check_mqtt(a, info)
    avr_images = build_avr_images(info, a.scenario)
    with open(a.scenario, encoding="utf-8", errors="replace") as f:
        as_run = scenario_as_run(f.read(), a.seed, a.duration, os.path.dirname(os.path.abspath(a.scenario)),
                                 a.kinematic)
    # The as-run copy must be as valid as the original: checked before the folder exists.
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", prefix="ftb-as-run-", delete=False) as f:
        f.write(as_run)
    try:
        scenario_info(f.name, "%s as run (%s)" % (a.scenario, " ".join(
            x for x, on in (("--kinematic", a.kinematic), ("--seed", a.seed is not None),
                            ("--duration", a.duration is not None)) if on) or "its robot model written out"))
    finally:
        os.unlink(f.name)
    run_dir = make_run_dir(a.runs_dir, info["name"])
    scn = os.path.join(run_dir, "scenario.yaml")
    try:
        with open(scn, "w") as f:
            f.write(as_run)
    except OSError as e:
        fail("cannot write %s: %s" % (scn, e.strerror or e), 1)
    if a.in_process:
        run_in_process(a, info, run_dir, scn)   # exits

    reservation = None
    if a.lcm_url:
        url = a.lcm_url
    else:
        url, reservation = reserve_private_bus()
    run_id = int(a.run_id) if a.run_id is not None else new_run_id()
    with open(os.path.join(run_dir, "bus.url"), "w") as f:
        f.write(url + "\n")
    with open(os.path.join(run_dir, "run.id"), "w") as f:   # the id the processes use, for
        f.write("%d\n" % run_id)       # tools that send controls (viewer)
    with open(os.path.join(run_dir, "launcher.pid"), "w") as f:
        f.write("%d\n" % os.getpid())
    # The run's secret key (common/bus_auth.h): every process signs what it sends with it and takes
    # only what is signed with it. Mode 0600 from the start; never on the bus.
    key_path = None if a.unsigned else busauth.new_key_file(run_dir)
    print("run bus: %s (run id %d)" % (url, run_id), flush=True)
    proc_url = url
    if "recv_buf_size" not in proc_url:
        # A bigger kernel receive buffer (capped by net.core.rmem_max) lets a
        # process that is not scheduled for a while lose no packets: a lost
        # task or status is repaired by the protocol, but later, which would
        # change the run. It is a local option: spy and logplayer still meet us.
        proc_url += ("&" if "?" in proc_url else "?") + "recv_buf_size=4194304"
    env = dict(os.environ, LCM_DEFAULT_URL=proc_url, FTB_LAUNCHER_PID=str(os.getpid()))
    env["FTB_RUN_ID"] = str(run_id)
    env.pop("FTB_RUN_KEY", None)
    if key_path:
        env["FTB_RUN_KEY"] = key_path
    # which robot process hosts which robots, for every process: a robot's command, status and radio
    # are taken only from its host (the arena's acks, bus_auth's owner check)
    host_ids = [i for i in info["robots"] if i not in avr_images]
    per_proc = int(a.robots_per_process or 0) or max(1, len(host_ids))
    owners = ["R%02d=%d" % (rid, rid) for rid in sorted(avr_images)]
    for group in (host_ids[i:i + per_proc] for i in range(0, len(host_ids), per_proc)):
        name = "R%02d" % group[0] if len(group) == 1 else "R%02d-R%02d" % (group[0], group[-1])
        owners.append("%s=%s" % (name, ",".join(map(str, group))))
    env["FTB_ACK_OWNERS"] = ";".join(owners)
    # Closed to other hosts (common/bus_filter.h): the processes take packets from this host only,
    # unless the bus is meant to cross hosts (ttl >= 1, opt-in: --lcm-url): then from any, signed.
    ttl = re.search(r"[?&]ttl=(\d+)", url)
    if ttl and int(ttl.group(1)) >= 1:
        env["FTB_BUS_PEERS"] = "any"
        print("run: the bus crosses hosts (ttl=%s): packets from other hosts are taken if signed with the "
              "run's key" % ttl.group(1), flush=True)
    else:
        env.pop("FTB_BUS_PEERS", None)
    common = ["--scenario", scn, "--lcm", proc_url]
    quiet = ["--quiet"] if a.quiet else []
    stderr_log = open(os.path.join(run_dir, "stderr.txt"), "w")
    procs = Procs(stderr_log)
    broker = None   # the run's MQTT broker (link: mqtt)
    interrupted = []

    def on_signal(sig, frame):
        interrupted.append(sig)
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT):
        signal.signal(sig, on_signal)

    log = os.path.join(run_dir, "bus.lcmlog")
    code = 1
    failure = None
    t_start = time.monotonic()
    try:
        # LCM 1.3.1's lcm-logger drops messages whenever its 30-message queue
        # fills; the preloaded shim lifts that limit (common/shim/logger_unbounded.c).
        # It dies with us by SIGINT, with which it closes the log cleanly.
        logger_env = dict(env, LD_PRELOAD=LOGGER_SHIM)
        logger_out = open(os.path.join(run_dir, "lcm-logger.txt"), "w")   # its chatter, off the terminal
        procs.start("lcm-logger", ["lcm-logger", "-q", "-f", "--lcm-url=" + proc_url, log],
                    cpus=LOGGER_CPUS, death_signal=signal.SIGINT, env=logger_env,
                    stdout=logger_out, stderr=subprocess.STDOUT)
        t0 = time.monotonic()
        while not os.path.exists(log) and time.monotonic() - t0 < 5:
            time.sleep(0.02)
        if not os.path.exists(log):
            raise RuntimeError("lcm-logger did not start (no %s after 5 s)" % log)
        if a.view:   # it prints its address; it stops with the run (replay with make view LOG=)
            procs.start("viewer", [os.path.join(ROOT, "build", "venv", "bin", "python"),
                                   os.path.join(ROOT, "tools", "viewer", "viewer.py"), "--run", run_dir,
                                   "--port", str(a.view_port)], cpus=LOGGER_CPUS, env=env)
        if info["mqtt"]:   # paper 003's chain: the broker, the command center's bridge, a relay per robot
            broker = mqtt_broker.Broker(run_dir, run_id, info["mqtt"], a.mqtt_listen)
            start_broker(procs, broker, env)
            print("run: MQTT broker on %s:%d, topics %s/... (%s)" % (a.mqtt_listen, broker.port, broker.root,
                  os.path.relpath(broker.conf, os.getcwd())), flush=True)
            procs.start("mqtt-bridge", [os.path.join(BIN, "mqtt-bridge"), "--ids", ",".join(map(str, info["mqtt"])),
                                        "--root", broker.root, "--cred", broker.cred["bridge"], "--host", broker.host,
                                        "--port", str(broker.port), "--lcm", proc_url,
                                        "--counts", os.path.join(broker.dir, "counts.json")] + quiet,
                        cpus=SIM_CPUS, env=env)
        ids, per = host_ids, per_proc   # host-built robots, and how many each robot process hosts
        for rid, (elf, header) in sorted(avr_images.items()):   # an AVR image under simavr each
            on_mqtt = rid in info["mqtt"]
            pty = ["--uart-pty", os.path.join(run_dir, "R%02d.pty" % rid)] if a.avr_serial or on_mqtt else []
            line = ["--motor-line", os.path.join(run_dir, "R%02d.motor" % rid)] if on_mqtt else []
            procs.start("R%02d" % rid, [os.path.join(BIN, "avr-robot"), "--id", str(rid), "--elf", elf,
                                        "--board", header] + pty + line + common + quiet, cpus=SIM_CPUS, env=env)
            if pty:   # the cable: serial-bridge on the pty's other side, at the firmware's 38400 baud
                t0 = time.monotonic()
                while not os.path.exists(pty[1]) and time.monotonic() - t0 < 10:
                    time.sleep(0.02)
                if not os.path.exists(pty[1]):
                    raise RuntimeError("R%02d wrote no %s within 10 s" % (rid, pty[1]))
                with open(pty[1]) as f:
                    device = f.read().strip()
                while line and not os.path.exists(line[1]) and time.monotonic() - t0 < 10:
                    time.sleep(0.02)
                if on_mqtt:   # its ESP8266: the relay between the UART and the broker
                    procs.start("relay-R%02d" % rid, [os.path.join(BIN, "relay"), "--id", str(rid), "--device", device,
                                                      "--root", broker.root, "--cred", broker.cred["r%02d" % rid],
                                                      "--host", broker.host, "--port", str(broker.port)]
                                + line + quiet, cpus=SIM_CPUS, env=env)
                else:
                    procs.start("bridge-R%02d" % rid, [os.path.join(BIN, "serial-bridge"), "--device", device,
                                                       "--baud", "38400", "--id", str(rid), "--lcm", proc_url],
                                cpus=SIM_CPUS, env=env)
        for group in (ids[i:i + per] for i in range(0, len(ids), per)):
            name = "R%02d" % group[0] if len(group) == 1 else "R%02d-R%02d" % (group[0], group[-1])
            argv = [os.path.join(BIN, "robot"), "--id", ",".join(map(str, group))] + common
            if a.no_robots:   # another machine starts them (docs/scale.md, "Several machines")
                print("run: start on the robots' machine (scenario: a copy of %s%s): FTB_RUN_ID=%d%s %s"
                      % (scn, ", the key: a copy of " + key_path + " (mode 0600)" if key_path else "", run_id,
                         " FTB_RUN_KEY=" + shlex.quote(key_path) if key_path else "",
                         " ".join(shlex.quote(x) for x in argv)), flush=True)
                continue
            if a.robots_netns:   # nsenter execs the robot in place: its death signal holds
                argv = ["nsenter", "--net=" + os.path.join("/run/netns", a.robots_netns), "--"] + argv
            procs.start(name, argv, cpus=SIM_CPUS, env=env)
        procs.start("cc", [os.path.join(BIN, "cc")] + common + quiet, cpus=SIM_CPUS, env=env)
        if info.get("camera") == "1":   # overhead camera emulator + tracker (sim/camera)
            procs.start("camera", [os.path.join(BIN, "camera")] + common + quiet, cpus=LOGGER_CPUS, env=env)
        arena = procs.start("arena", [os.path.join(BIN, "arena"), "--speed", a.speed,
                                      "--summary", os.path.join(run_dir, "summary.json")]
                            + common + quiet, cpus=SIM_CPUS, env=env)
        t_arena = time.monotonic()
        broker_gone = None   # (wall time, what): the broker died; the run goes on BROKER_GRACE_S, then fails
        while failure is None:
            if broker_gone and time.monotonic() - broker_gone[0] >= BROKER_GRACE_S:
                failure = broker_gone[1]
                break
            if restart and broker:   # --broker-restart: the broker away for GAP s, then back
                restart = broker_restart(procs, broker, restart, time.monotonic() - t_arena, env)
            if interrupted:
                procs.signal_all(signal.SIGINT, ["arena"])
                try:
                    arena.wait(10)
                except subprocess.TimeoutExpired:
                    pass
                failure = "interrupted (%s)" % signal.Signals(interrupted[0]).name
                break
            for name, p in procs.procs:
                rc = p.poll()
                if rc is None or name == "arena" and rc == 0:
                    continue
                what = ("was killed by signal %d (%s)" % (-rc, signal.Signals(-rc).name)
                        if rc < 0 else "exited with status %d" % rc)
                if name == "mqtt-broker":
                    if not broker_gone:   # the relays stop their robots within 1 s: let the record show it
                        broker_gone = (time.monotonic(), "%s (pid %d) %s: the MQTT broker is gone, the robots behind "
                                       "it are cut off" % (name, p.pid, what))
                        print("run: %s; the run goes on %.1f s to record the robots stopping, then fails"
                              % (broker_gone[1], BROKER_GRACE_S), file=sys.stderr, flush=True)
                    continue
                if name == "arena" or rc != 0:
                    failure = "%s (pid %d) %s" % (name, p.pid, what)
                    state = proc_state(arena.pid) if name != "arena" else None
                    if state in ("T", "t"):   # the others gave up waiting for its ticks: it is the stall
                        failure = ("arena (pid %d) is stopped (state %s: SIGSTOP or a debugger), the stalled "
                                   "process: %s" % (arena.pid, state, failure))
                    if broker_gone:
                        failure = "%s; then %s" % (broker_gone[1], failure)
                    break
            if arena.poll() == 0:
                if broker_gone:
                    failure = broker_gone[1]
                break
            time.sleep(0.05)
        if failure is None:
            # The arena ended the run: the others see SIM_TICK -1 and exit.
            workers = [n for n, _ in procs.procs if n not in ("lcm-logger", "arena", "viewer")]
            procs.wait_all(5.0, workers)
            bad = [(n, p.returncode) for n, p in procs.procs if n in workers and p.returncode]
            if bad:
                failure = ", ".join("%s exited with status %s" % b for b in bad)
    except Exception as e:      # a crash of our own: still stop the run and write its summary
        failure = "launcher error: %s: %s" % (type(e).__name__, e)
        print("run: %s" % failure, file=sys.stderr)
    finally:
        procs.kill_all()
        procs.flush_stderr()
        if reservation:
            reservation.close()
    if failure is None:
        code = 0
    elif failure.startswith("interrupted"):
        code = 130
        print("run: %s" % failure, file=sys.stderr)
    else:
        code = 1
        arena_says = procs.stall_reason()
        if arena_says and failure.startswith("arena "):
            failure = "%s: %s" % (failure, arena_says)
        print("run: run failed: %s" % failure, file=sys.stderr)

    finish_run(a, info, run_dir, run_id, url, log, failure, code, t_start, interrupted, broker, procs)


if __name__ == "__main__":
    try:
        main()
    except OSError as e:   # the run folder cannot be written (a full disk): one line, not a traceback
        print("run: %s%s" % (e.filename + ": " if e.filename else "", e.strerror or e), file=sys.stderr)
        sys.exit(1)

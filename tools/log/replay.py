#!/usr/bin/env python3
"""Play a run's log back onto LCM at its simulated pace (make replay LOG=...).

    build/venv/bin/python tools/log/replay.py runs/<run>/bus.lcmlog [--speed 1|FACTOR|max]
                                          [--lcm-url URL] [--quiet]

The pace comes from the run's own simulated clock, not from the log's
timestamps (a run recorded at SPEED=max has its wall-clock times, a second
for minutes of simulation): each SIM_TICK goes out at
start + (its utime - the first tick's utime) / speed of wall time, and the
messages logged after it (acks, statuses, tasks, camera poses) go out at
once after it, in log order, until the next tick. So a 10 s run plays in
10 s at --speed 1 and 2 s at --speed 5, whatever speed it was recorded at.
A log without SIM_TICK (a run on hardware) is paced by its timestamps.
--speed max publishes as fast as it can. Every event of the log is
published, on LCM_DEFAULT_URL, else --lcm-url, else LCM's default
(udpm://239.255.76.67:7667?ttl=0, which make spy watches).
Exit status: 0 done, 2 bad arguments or an unreadable log, 3 LCM error,
130 interrupted.
"""
import argparse
import os
import struct
import sys
import time

import lcmlog

# sim_tick_t starts (after its 8-byte fingerprint) with int64 utime [us]:
# read it without decoding the whole message.
TICK_UTIME = struct.Struct(">q")
DEFAULT_URL = "udpm://239.255.76.67:7667?ttl=0"


def sim_utime(channel, data):
    """Simulated time [us] of a SIM_TICK, else None."""
    if channel != "SIM_TICK" or len(data) < 16:
        return None
    return TICK_UTIME.unpack_from(data, 8)[0]


def replay(lc, log, speed, quiet=False):
    """Publish every event of log; returns (events, ticks, simulated s, wall s)."""
    have_ticks = any(ch == "SIM_TICK" for _, _, ch, _ in lcmlog.events(log))
    t0 = time.monotonic()
    first = None          # first pacing time [us] (sim utime or log timestamp)
    n = ticks = 0
    last = None
    for _, ts, ch, data in lcmlog.events(log):
        pace = sim_utime(ch, data) if have_ticks else ts
        if pace is not None:
            if ch == "SIM_TICK":
                ticks += 1
            if first is None:
                first = pace
            last = pace
            if speed:
                delay = t0 + (pace - first) * 1e-6 / speed - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
        lc.publish(ch, data)
        n += 1
        if not quiet and n % 5000 == 0:
            print("replay: %d events, %.1f s simulated" % (n, (last - first) * 1e-6), file=sys.stderr)
    sim_s = (last - first) * 1e-6 if first is not None else 0.0
    return n, ticks, sim_s, time.monotonic() - t0


def main():
    ap = argparse.ArgumentParser(prog="replay.py", description=__doc__.split("\n\n")[0],
                                 epilog="Pacing: see the head of tools/log/replay.py.")
    ap.add_argument("log", help="a run's bus.lcmlog")
    ap.add_argument("--speed", default="1", help="max, or a factor of simulated time (default 1)")
    ap.add_argument("--lcm-url", help="LCM URL to publish on (default: LCM_DEFAULT_URL, else %s)" % DEFAULT_URL)
    ap.add_argument("--quiet", action="store_true", help="only the closing line")
    a = ap.parse_args()
    speed = 0.0
    if a.speed != "max":
        try:
            speed = float(a.speed)
            if not 0 < speed <= 1000:
                raise ValueError
        except ValueError:
            print("replay: --speed: '%s' is neither max nor a factor in (0, 1000]" % a.speed, file=sys.stderr)
            sys.exit(2)
    try:
        with open(a.log, "rb"):
            pass
    except OSError as e:
        print("replay: %s: cannot read: %s" % (a.log, e.strerror or e), file=sys.stderr)
        sys.exit(2)
    url = a.lcm_url or os.environ.get("LCM_DEFAULT_URL") or DEFAULT_URL
    import lcm   # the PyPI wheel (build/venv); only needed to publish
    try:
        lc = lcm.LCM(url)
    except (RuntimeError, OSError) as e:
        print("replay: cannot open LCM at %s: %s" % (url, e), file=sys.stderr)
        sys.exit(3)
    try:
        n, ticks, sim_s, wall_s = replay(lc, a.log, speed, a.quiet)
    except lcmlog.LogError as e:
        print("replay: %s" % e, file=sys.stderr)
        sys.exit(2)
    except KeyboardInterrupt:
        print("replay: interrupted", file=sys.stderr)
        sys.exit(130)
    print("replay: %d events (%d ticks, %.2f s simulated) in %.2f s wall at speed %s on %s"
          % (n, ticks, sim_s, wall_s, a.speed, url))


if __name__ == "__main__":
    main()

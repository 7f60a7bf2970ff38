#!/usr/bin/env python3
"""Print, as JSON, the number of events per channel of a run's log and each
robot's last true pose (from SIM_TICK):

    python3 tools/log/log_truth.py runs/<run>/bus.lcmlog

{"SIM_TICK": 4210, ..., "last_truth": {"1": [x_mm, y_mm, theta_deg], ...}}
It reads the log with tools/log/lcmlog.py (the one reader) and the generated
Python types. A truncated log is read up to its last whole event (exit 0);
a SIM_TICK that does not decode counts as "undecodable"; an unreadable file
or one that is not an LCM log exits 2 with a message naming it.
"""
import argparse
import collections
import json
import math
import sys

import lcmlog


def main():
    ap = argparse.ArgumentParser(prog="log_truth.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("log", help="a run's bus.lcmlog")
    path = ap.parse_args().log
    counts = collections.Counter()
    last = {}
    try:
        for m in lcmlog.messages(path):
            counts[m.channel] += 1
            if m.channel != "SIM_TICK":
                continue
            if m.msg is None or lcmlog.type_name(m.msg) not in ("sim_tick_t", "sim_tick_v1_t"):   # another type
                counts["undecodable"] += 1
                continue
            for r in m.msg.truth:
                last[str(r.robot_id)] = [r.x_mm, r.y_mm, math.degrees(r.theta_rad)]
    except lcmlog.LogError as e:
        print("log_truth: %s" % e, file=sys.stderr)
        sys.exit(2)
    except OSError as e:
        print("log_truth: %s: cannot read: %s" % (path, e.strerror or e), file=sys.stderr)
        sys.exit(2)
    out = dict(counts)
    out["last_truth"] = last
    print(json.dumps(out))


if __name__ == "__main__":
    main()

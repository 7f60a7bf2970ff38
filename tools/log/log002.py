#!/usr/bin/env python3
"""Paper 002 in the arena: read one run folder (its bus.lcmlog and scenario.yaml).

What the robots did comes from their own broadcasts (RADIO_Rnn, KIND_STATE;
firmware/core/robot002.h: role = parked / active, arg = priority, the 3PLL
point, the mode and the count of 3PLL phases), what happened from the truth
in SIM_TICK:

    activation   a robot's role turns from parked to active (its priority)
    event        its count of 3PLL phases grows: a potential collision; the
                 robot nearest to it then (truth) is named
    switch       its 3PLL point changes during a phase
    formed       the first tick at which no robot is parked and every
                 follower's |e| (its head point d ahead to its slot, truth) is
                 <= settle_mm
    formed as heard  the same from the broadcast poses (the robots' own
                 odometry: what the robots know), with the largest true |e|
                 at that tick
    separation   the smallest distance between two axle centres (truth)
    closer than r  how many times a pair's centres came closer than r (radius_mm;
                 the contact of paper 002's robots of radius r/2: each pair counted
                 once each time it comes closer)

    tools/log/log002.py RUN_FOLDER [--csv FILE]   prints the above; --csv writes the
                                             truth every 10 ms (t_s, x/y/th per robot, min_dist_mm)
"""
import argparse
import json
import math
import os
import struct
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path[:0] = [os.path.join(ROOT, "tools", d) for d in ("launch", "log", "bench")]
import lcmlog  # noqa: E402
try:
    import numpy as np
except ImportError:          # system python: the few robots of the integration tests
    np = None

POINTS = "ABC"
ROLE_NONE = 0


def scenario_info(path):
    """The loaded scenario as JSON (scenario-check --json): robots and the init002 section."""
    p = subprocess.run([os.path.join(ROOT, "build", "bin", "scenario-check"), "--json", path],
                       capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("log002: %s" % (p.stdout + p.stderr).strip())
    info = json.loads(p.stdout)
    if "init002" not in info:
        sys.exit("log002: %s: no init002 section" % path)
    return info


def slot_error_mm(me, lead, slot, d_mm):
    """|HR of me - VR of lead at slot| (paper 002 eq 4) [mm]; poses (x, y, th)."""
    x, y, th = lead
    vx = x + slot[0] * math.sin(th) - slot[1] * math.cos(th)
    vy = y - slot[0] * math.cos(th) - slot[1] * math.sin(th)
    return math.hypot(me[0] + d_mm * math.cos(me[2]) - vx, me[1] + d_mm * math.sin(me[2]) - vy)


def first_late(followers, poses, lead, slots, c):
    """A follower whose |e| in poses exceeds settle_mm, or None. The one found is moved to the
    front of followers, so that while one lags each tick costs one call."""
    late = next((i for i in followers if slot_error_mm(poses[i], poses[lead], slots[i], c["head_mm"])
                 > c["settle_mm"]), None)
    if late is not None:
        followers.remove(late)
        followers.insert(0, late)
    return late


def closest(pts, r_mm=0.0):
    """(distance, a, b, near): the closest pair of points [(x, y), ...] and the set of pairs (a, b), a < b,
    closer than r_mm (numpy when there is one: the build/venv of make exp-002; 50 robots over 480 000 ticks)."""
    if np is not None and len(pts) > 8:
        p = np.asarray(pts)
        d2 = ((p[:, None, :] - p[None, :, :]) ** 2).sum(axis=2)
        np.fill_diagonal(d2, np.inf)
        a, b = divmod(int(d2.argmin()), len(pts))
        near = set()
        if d2[a, b] < r_mm * r_mm:
            near = {(int(i), int(j)) for i, j in np.argwhere(d2 < r_mm * r_mm) if i < j}
        return math.sqrt(d2[a, b]), min(a, b), max(a, b), near
    best, near = (math.inf, 0, 1), set()
    for a in range(len(pts)):
        for b in range(a + 1, len(pts)):
            d = math.dist(pts[a], pts[b])
            best = min(best, (d, a, b))
            if d < r_mm:
                near.add((a, b))
    return best + (near,)


def _fingerprint(name):
    return next(h for h, cls in lcmlog.types().items() if cls.__name__ == name)


# Fields read straight from the bytes (a 50-robot run logs millions of
# messages): offsets after the 8-byte fingerprint, big-endian, as in
# lcmtypes/*.lcm; the fingerprint is checked first, so a changed type is
# refused, never misread.
TICK_HEAD = struct.Struct(">qqiih")          # utime, run_id, tick, period_us, n_robots
SENSORS_LEN, RANGES_AT = 32, 30              # sim_robot_sensors_t without its ranges; n_ranges
TRUTH = struct.Struct(">hddddd")             # robot_id, x, y, theta, v, w
RADIO = struct.Struct(">qhhbfffffbbbhh")     # utime, from_id, seq, kind, x, y, theta, v, w, formation, slot, role,
#                                              peer, arg


def _truth_raw(data):
    """(tick, utime, (id, x_mm, y_mm, theta_rad, id, ...)) of a SIM_TICK's bytes: robots[]'s order."""
    utime, _, tick, _, n = TICK_HEAD.unpack_from(data, 8)
    at = 8 + TICK_HEAD.size
    if n not in _BLOCKS:
        _BLOCKS[n] = struct.Struct(">" + "%dxh" % RANGES_AT * n), struct.Struct(">" + "hddd16x" * n)
    no_ranges, truth_all = _BLOCKS[n]
    if not any(no_ranges.unpack_from(data, at)):   # no sensors entry has ranges: SENSORS_LEN each
        at += SENSORS_LEN * n
    else:
        for _ in range(n):
            at += SENSORS_LEN + 4 * struct.unpack_from(">h", data, at + RANGES_AT)[0]
    return tick, utime, truth_all.unpack_from(data, at)   # v and w skipped


_BLOCKS = {}         # robots -> (each sensors entry's n_ranges if none has ranges, the truth[] block)


def _as_dict(v):
    return {v[k]: v[k + 1:k + 4] for k in range(0, len(v), 4)}


def _truth(data):
    """(tick, utime, {robot_id: (x_mm, y_mm, theta_rad)}) of a SIM_TICK's bytes."""
    tick, utime, v = _truth_raw(data)
    return tick, utime, _as_dict(v)


class _Separation:
    """The closest pair and the pairs closer than r_mm of each tick, as closest() finds them one tick at a
    time, for many ticks at once with numpy (the same squared distances dx*dx + dy*dy, the same first
    smallest in robots[]'s order, the same sqrt; the first tick of the run's smallest kept), in the order of
    the ticks; with a CSV, each tick's row goes to done(t, tick, v, tick_min) in order. Without numpy, or
    when a tick's robots are not in the scenario's order, closest() itself, tick by tick."""
    CHUNK = 2000

    def __init__(self, ids, r_mm, out, done):
        self.ids, self.r2, self.r_mm, self.out, self.done = ids, r_mm * r_mm, r_mm, out, done
        self.rows, self.near_before, self.prev_near = [], set(), None
        n = len(ids)
        self.vec = np is not None and n > 8
        if self.vec:
            self.iu = np.triu_indices(n, 1)
            self.want = np.asarray(ids)

    def add(self, t, tick, v):
        if self.vec and v[0::4] == tuple(self.ids):
            self.rows.append((t, tick, v))
            if len(self.rows) == self.CHUNK:
                self.flush()
            return
        self.flush()
        truth = _as_dict(v)
        tick_min, a, b, near = closest([truth[i][:2] for i in self.ids], self.r_mm)
        self.out["r_contacts"] += len(near - self.near_before)
        self.near_before = near
        self.prev_near = None
        if tick_min < self.out["min_sep_mm"]:
            self.out["min_sep_mm"], self.out["min_sep"] = tick_min, (t, self.ids[a], self.ids[b])
        self.done(t, tick, v, tick_min)

    def flush(self):
        if not self.rows:
            return
        m = len(self.rows)
        p = np.asarray([r[2] for r in self.rows]).reshape(m, len(self.ids), 4)
        i, j = self.iu
        dx, dy = p[:, i, 1] - p[:, j, 1], p[:, i, 2] - p[:, j, 2]
        d2 = dx * dx + dy * dy                               # ticks x pairs (a < b, row-major: argmin's order)
        at = d2.argmin(axis=1)
        dmin = np.sqrt(d2[np.arange(m), at])
        near = d2 < self.r2
        if self.prev_near is None:                          # the pairs near the tick before the chunk
            self.prev_near = np.zeros(len(i), bool)
            for a, b in self.near_before:
                self.prev_near[np.flatnonzero((i == a) & (j == b))] = True
        prev = np.concatenate([self.prev_near[None, :], near[:-1]])
        self.out["r_contacts"] += int((near & ~prev).sum())  # pairs not near the tick before
        self.prev_near = near[-1]
        self.near_before = {(int(a), int(b)) for a, b in zip(i[near[-1]], j[near[-1]])}
        k = int(dmin.argmin())                               # the chunk's first smallest
        if dmin[k] < self.out["min_sep_mm"]:
            t = self.rows[k][0]
            self.out["min_sep_mm"], self.out["min_sep"] = float(dmin[k]), (t, self.ids[i[at[k]]], self.ids[j[at[k]]])
        for k, (t, tick, v) in enumerate(self.rows):
            self.done(t, tick, v, float(dmin[k]))
        self.rows = []


def analyse(run_dir, csv_path=None):
    info = scenario_info(os.path.join(run_dir, "scenario.yaml"))
    c = info["init002"]
    ids = [r["id"] for r in info["robots"]]
    slots = {s["id"]: (s["right_mm"], s["back_mm"]) for s in c["slots"]}
    lead = c["leader"]
    followers = [i for i in ids if i != lead]
    state = {i: None for i in followers}          # last (role, arg) heard
    out = {"activations": [], "events": [], "switches": [], "formed_s": None, "formed_heard_s": None,
           "true_e_mm": None, "min_sep_mm": math.inf, "r_contacts": 0,
           "min_sep": None, "ids": ids, "d_safe_mm": 2 * c["radius_mm"], "settle_mm": c["settle_mm"]}
    heard, parked = {}, set(followers)
    order = list(followers)                       # for the robots' own view of "formed"
    # SIM_TICK's head and truth[] are the same in both shapes (lcmtypes/legacy/)
    tick_fps, radio_fp = {_fingerprint("sim_tick_t"), _fingerprint("sim_tick_v1_t")}, _fingerprint("radio_msg_t")
    csv = open(csv_path, "w") if csv_path else None
    if csv:
        csv.write("t_s," + ",".join("x%d_mm,y%d_mm,th%d_rad" % (i, i, i) for i in ids) + ",min_dist_mm\n")
    last_csv = [-1]

    def csv_row(t, tick, v, tick_min):
        if csv and tick // 10 != last_csv[0]:
            last_csv[0] = tick // 10
            truth = _as_dict(v)
            csv.write("%.3f,%s,%.3f\n" % (t, ",".join("%.3f,%.3f,%.5f" % truth[i] for i in ids), tick_min))
    sep = _Separation(ids, c["radius_mm"], out, csv_row)
    v = ()                                        # the last tick's truth, raw (_truth_raw); truth: as a dict
    for _, _, ch, data in lcmlog.events(os.path.join(run_dir, "bus.lcmlog")):
        if ch.startswith("RADIO_R") and data[:8] == radio_fp:
            utime, rid, _, kind, x, y, th, _, _, _, _, role, _, arg = RADIO.unpack_from(data, 8)
            if kind != 1:
                continue
            heard[rid] = (x, y, th)
            if rid not in state:
                continue
            t, arg = utime * 1e-6, arg & 0xffff
            prev = state[rid]
            state[rid] = (role, arg)
            if role != ROLE_NONE:
                parked.discard(rid)
            if prev is None or prev[1] == arg and prev[0] == role:
                continue
            if prev[0] == ROLE_NONE and role != ROLE_NONE:
                out["activations"].append((t, rid, arg & 127))
            reactions, point, mode = arg >> 11 & 15, arg >> 7 & 3, arg >> 9 & 3
            if reactions != prev[1] >> 11 & 15:
                truth = _as_dict(v)
                near = min((j for j in truth if j != rid), key=lambda j: math.dist(truth[j][:2], truth[rid][:2]),
                           default=None)
                dist = math.dist(truth[near][:2], truth[rid][:2]) if near else math.nan
                out["events"].append((t, rid, near, dist, POINTS[point]))
            if mode == 2 and point != (prev[1] >> 7 & 3):   # during a phase or at a re-arm
                out["switches"].append((t, rid, POINTS[prev[1] >> 7 & 3], POINTS[point]))
        elif ch == "SIM_TICK" and data[:8] in tick_fps:
            tick, utime, tv = _truth_raw(data)
            if tick < 0:
                continue
            v, t = tv, utime * 1e-6
            sep.add(t, tick, v)   # the separations and the CSV row (in tick order, in chunks)
            if out["formed_s"] is None and not parked and first_late(followers, _as_dict(v), lead, slots, c) is None:
                out["formed_s"] = t
            if out["formed_heard_s"] is None and not parked and len(heard) == len(ids) and \
                    first_late(order, heard, lead, slots, c) is None:
                out["formed_heard_s"] = t
                truth = _as_dict(v)
                out["true_e_mm"] = max(slot_error_mm(truth[i], truth[lead], slots[i], c["head_mm"]) for i in followers)
    sep.flush()
    if csv:
        csv.close()
    with open(os.path.join(run_dir, "summary.json")) as f:
        s = json.load(f)
    out["contacts"] = s["validator"]["robot_robot_contacts"]
    out["truth_hash"] = s["truth_hash"]
    out["result"] = s["result"]
    return out


def report(a):
    for t, i, p in a["activations"]:
        print("step  t=%7.3f s robot %d active, priority %d" % (t, i, p))
    for t, i, j, d, pt in a["events"]:
        print("event t=%7.3f s robot %d potential collision, nearest robot %s (%.1f mm): 3PLL point %s"
              % (t, i, j, d, pt))
    for t, i, p, q in a["switches"]:
        print("switch t=%7.3f s robot %d point %s -> %s" % (t, i, p, q))
    if a["formed_heard_s"] is not None:
        print("formed as heard (the robots' broadcasts) at %.3f s; the largest true |e| then %.1f mm"
              % (a["formed_heard_s"], a["true_e_mm"]))
    t, x, y = a["min_sep"]
    print("result: %s, min separation %.1f mm (robots %d-%d at %.3f s; d_safe %.0f), centres closer than r: %d, "
          "truth hash %s, collisions: %d" % ("formed at %.3f s" % a["formed_s"] if a["formed_s"] is not None
                                             else "NOT formed", a["min_sep_mm"], x, y, t, a["d_safe_mm"],
                                             a["r_contacts"], a["truth_hash"], a["contacts"]))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", help="a run folder of a scenario with an init002 section")
    ap.add_argument("--csv", help="write the truth every 10 ms here")
    args = ap.parse_args()
    if not os.path.exists(os.path.join(args.run, "bus.lcmlog")):
        sys.exit("log002: %s: no bus.lcmlog" % args.run)
    report(analyse(args.run, args.csv))


if __name__ == "__main__":
    main()

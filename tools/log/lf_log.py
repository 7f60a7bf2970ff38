"""lf_log: paper 001's role switching read back from a run's LCM log (the
arena's truth and the robots' own radio messages), for tools/exp/exp_001.py
and tests/integration/it_lf.py.

    switches(log)        -> [(t_s, kind, from_id, peer_id)] of every LEAD_REQUEST /
                            GRANT / RELEASE sent on RADIO_Rnn, in time order
    leaders(log)         -> the most robots that said ROLE_LEADER at one time, and how long
                            the team had none at the longest [s] (from the role field of
                            every transmission: what each robot's firmware says of itself)
    settling(log, ...)   -> the settling time of the separation after the start and after
                            each grant and release (two robots, S001-E2), in the truth or in
                            the robots' own estimates (estimates(log))
    follow_errors(log, ...) -> mean |dl|, |dphi|, theta_e while one robot follows the other
    track_heading_error(log, ...) -> mean |theta_e| re-derived for every row: the direction of
                            the reference point's motion (eq 1) less that of the follower's front point
    table_errors(log, ...) -> Table 1's errors of a two-robot run with a role switch, before the
                            first grant and after it (whichever robot follows, at eq 4's bearing
                            while the roles are switched), and over both
    scenario_h_mm(path)  -> the leader_follower section's h_mm (the followers' front point)

Kinds are radio_msg_t.KIND_* (lcmtypes/radio_msg_t.lcm). Separation: the
follower's true front point (h ahead of its axle) from the leader's true axle
centre, as in Table 1 (tools/exp/exp_001.py arena_stats); which robot follows
which comes from the grants and releases.
"""
import math
import re

import lcmlog

REQUEST, GRANT, RELEASE = 2, 3, 4
NAMES = {REQUEST: "request", GRANT: "grant", RELEASE: "release"}
LEADER = 1


def scenario_h_mm(path):
    """h_mm of a scenario's leader_follower section (100, the loader's default, if it names none)."""
    m = re.search(r"^leader_follower:\n(?:[ #].*\n)*?\s+h_mm:\s*([0-9.]+)", open(path).read(), re.M)
    return float(m.group(1)) if m else 100.0


def radio(log):
    """(t_s, msg) of every robot-to-robot transmission, in log order."""
    for m in lcmlog.messages(log):
        if m.msg is not None and m.channel.startswith("RADIO_R"):
            yield m.msg.utime * 1e-6, m.msg


def switches(log):
    return [(t, m.kind, m.from_id, m.peer_id) for t, m in radio(log) if m.kind in NAMES]


def leaders(log):
    """(most leaders at once, longest time without one [s]) from the role each robot last sent."""
    role, most, since_none, longest_none = {}, 0, None, 0.0
    for t, m in sorted(radio(log), key=lambda e: e[0]):
        role[m.from_id] = m.role
        n = sum(1 for r in role.values() if r == LEADER)
        most = max(most, n)
        if n == 0 and since_none is None:
            since_none = t
        elif n and since_none is not None:
            longest_none = max(longest_none, t - since_none)
            since_none = None
    return most, longest_none


def truth(log):
    """(t_s, {robot_id: truth pose}) per SIM_TICK."""
    for m in lcmlog.messages(log, channels=["SIM_TICK"]):
        if m.msg is not None:
            yield m.msg.utime * 1e-6, {r.robot_id: r for r in m.msg.truth}


def estimates(log):
    """(t_s, {robot_id: pose}) at each STATUS_Rnn: every robot's own estimate as last reported (x_mm,
    y_mm, theta_rad), what its firmware sees."""
    last = {}
    for m in lcmlog.messages(log):
        if m.msg is not None and m.channel.startswith("STATUS_R"):
            last[m.msg.robot_id] = m.msg
            yield m.msg.utime * 1e-6, dict(last)


def follow_errors(log, leader_id, follower_id, ld_mm, phid_deg, h_mm, t0_s=10.0):
    """Mean |l - l^d| [mm], |phi - phi^d| [deg], |theta_L - theta_F| [deg] of the truth while follower_id
    follows leader_id at (ld_mm, phid_deg) (between the grants and releases), after t0_s; and the samples."""
    events = [(t, k, f, p) for t, k, f, p in switches(log) if k in (GRANT, RELEASE)]
    n, sl, sp, st, pair = 0, 0.0, 0.0, 0.0, (leader_id, follower_id)
    for t, tr in truth(log):
        while events and t >= events[0][0]:
            pair = (events[0][3], events[0][2])
            events.pop(0)
        if t < t0_s or pair != (leader_id, follower_id):
            continue
        L, F = tr[leader_id], tr[follower_id]
        fx = F.x_mm + h_mm * math.cos(F.theta_rad) - L.x_mm
        fy = F.y_mm + h_mm * math.sin(F.theta_rad) - L.y_mm
        n += 1
        sl += abs(math.hypot(fx, fy) - ld_mm)
        sp += abs(math.degrees(math.remainder(math.atan2(fy, fx) - L.theta_rad - math.radians(phid_deg), 2 * math.pi)))
        st += abs(math.degrees(math.remainder(L.theta_rad - F.theta_rad, 2 * math.pi)))
    return (sl / n, sp / n, st / n, n) if n else (float("nan"),) * 3 + (0,)


def heading_step(prev, t, ref, front, t0_s, window_s):
    """One step of the re-derived theta_e (track_heading_error): prev is (t, ref, front) of the window's
    start or None; returns (prev, the angle [deg] between the reference point's and the front point's
    motion over the window, or None: the window not over, before t0_s, or either point still)."""
    if prev is None:
        return (t, ref, front), None
    if t - prev[0] < window_s:
        return prev, None
    _, r0, f0 = prev
    dr, df = (ref[0] - r0[0], ref[1] - r0[1]), (front[0] - f0[0], front[1] - f0[1])
    if t < t0_s or math.hypot(*dr) < 1e-3 or math.hypot(*df) < 1e-3:
        return (t, ref, front), None
    return (t, ref, front), abs(math.degrees(math.remainder(math.atan2(dr[1], dr[0]) - math.atan2(df[1], df[0]),
                                                            2 * math.pi)))


def track_heading_error(log, leader_id, follower_id, ld_mm, phid_deg, h_mm, t0_s=10.0, window_s=0.2):
    """Mean |theta_e| [deg] with one definition for every row of Table 1: the angle between the
    direction in which the reference point moves (eq 1: P_r = P_L + l^d (cos, sin)(phi^d + theta_L),
    differenced over window_s) and the direction in which the follower's front point moves (eq 2,
    differenced the same way), in the truth, while follower_id follows leader_id, after t0_s.
    Paper 001 defines theta_r = theta_L ("the orientation of the reference robot ... is same as the
    orientation of the leader"), so theta_L - theta_F (follow_errors) is the paper's theta_e; on a
    circle it cannot be small for a follower off the leader's radius line (for phi^d 135, 157 or 202
    deg on a 2.3 m ICC it is 20-30 deg in any rigid formation), while this one is zero for a follower
    that keeps its slot on any path. Returns (mean deg, samples)."""
    events = [(t, k, f, p) for t, k, f, p in switches(log) if k in (GRANT, RELEASE)]
    pair, prev, n, s = (leader_id, follower_id), None, 0, 0.0
    phid = math.radians(phid_deg)
    for t, tr in truth(log):
        while events and t >= events[0][0]:
            pair = (events[0][3], events[0][2])
            events.pop(0)
        if pair != (leader_id, follower_id):
            prev = None
            continue
        L, F = tr[leader_id], tr[follower_id]
        ref = (L.x_mm + ld_mm * math.cos(phid + L.theta_rad), L.y_mm + ld_mm * math.sin(phid + L.theta_rad))
        front = (F.x_mm + h_mm * math.cos(F.theta_rad), F.y_mm + h_mm * math.sin(F.theta_rad))
        prev, e = heading_step(prev, t, ref, front, t0_s, window_s)
        if e is not None:
            n += 1
            s += e
    return (s / n if n else float("nan")), n


def table_errors(log, leader_id, follower_id, ld_mm, phid_deg, h_mm, t0_s=30.0, window_s=0.2):
    """Paper 001's Table 1 errors, "mean value before and after switching of roles", of a two-robot run:
    {"before": ..., "after": ..., "all": ...}, each a dict of mean |l - l^d| [mm] ("dl"), |phi - phi^d| [deg]
    ("dphi"), the re-derived theta_e [deg] ("theta", as track_heading_error), |theta_L - theta_F| [deg]
    ("thlf") and the tick samples ("n", "n_theta"), over t >= t0_s. "before": until the first LEAD_GRANT
    (leader_id leads, follower_id follows at phi^d); "after": from it on: while the roles are switched the
    lender follows the borrower at phi^d + pi (eq 4, l^d unchanged), after the release as before. The
    follower's true front point (h_mm ahead of its axle) from the leader's true axle centre, whichever
    robot follows."""
    events = [(t, k, f, p) for t, k, f, p in switches(log) if k in (GRANT, RELEASE)]
    phid = math.radians(phid_deg)
    acc = {k: [0, 0.0, 0.0, 0.0, 0, 0.0] for k in ("before", "after")}   # n, dl, dphi, thlf, n_theta, theta
    pair, bearing, phase, prev = (leader_id, follower_id), phid, "before", None
    for t, tr in truth(log):
        while events and t >= events[0][0]:
            _, kind, frm, peer = events.pop(0)
            pair = (peer, frm)   # a grant: the granter follows the grantee; a release: the releaser follows
            bearing = phid if pair == (leader_id, follower_id) else math.fmod(phid + math.pi, 2 * math.pi)
            phase, prev = "after", None
        L, F = tr.get(pair[0]), tr.get(pair[1])
        if L is None or F is None:
            continue
        front = (F.x_mm + h_mm * math.cos(F.theta_rad), F.y_mm + h_mm * math.sin(F.theta_rad))
        ref = (L.x_mm + ld_mm * math.cos(bearing + L.theta_rad), L.y_mm + ld_mm * math.sin(bearing + L.theta_rad))
        a = acc[phase]
        if t >= t0_s:
            fx, fy = front[0] - L.x_mm, front[1] - L.y_mm
            a[0] += 1
            a[1] += abs(math.hypot(fx, fy) - ld_mm)
            a[2] += abs(math.degrees(math.remainder(math.atan2(fy, fx) - L.theta_rad - bearing, 2 * math.pi)))
            a[3] += abs(math.degrees(math.remainder(L.theta_rad - F.theta_rad, 2 * math.pi)))
        prev, e = heading_step(prev, t, ref, front, t0_s, window_s)
        if e is not None:
            a[4] += 1
            a[5] += e

    def mean(a):
        nan = float("nan")
        return {"n": a[0], "dl": a[1] / a[0] if a[0] else nan, "dphi": a[2] / a[0] if a[0] else nan,
                "thlf": a[3] / a[0] if a[0] else nan, "n_theta": a[4], "theta": a[5] / a[4] if a[4] else nan}
    both = [x + y for x, y in zip(acc["before"], acc["after"])]
    return {"before": mean(acc["before"]), "after": mean(acc["after"]), "all": mean(both)}


def separation_error(leader, follower, ld_mm, h_mm):
    fx = follower.x_mm + h_mm * math.cos(follower.theta_rad) - leader.x_mm
    fy = follower.y_mm + h_mm * math.sin(follower.theta_rad) - leader.y_mm
    return math.hypot(fx, fy) - ld_mm


def settling(log, leader_id, follower_id, ld_mm, h_mm, band=0.02, poses=truth):
    """Segments [(start_s, end_s, settle_s or None)] of a two-robot run: the
    start and each grant or release opens one; settle_s is the time from its
    start to the last instant |l - l^d| > band l^d within it (0 if never),
    None if it is still outside the band at the segment's end. poses: truth (the arena's) or
    estimates (the robots' own)."""
    events = [(t, k, f, p) for t, k, f, p in switches(log) if k in (GRANT, RELEASE)]
    segs, pair = [], (leader_id, follower_id)
    start, last_out, out_now, t_end = 0.0, None, False, 0.0
    ev = iter(events)
    nxt = next(ev, None)
    for t, tr in poses(log):
        while nxt is not None and t >= nxt[0]:
            segs.append((start, nxt[0], None if out_now else (0.0 if last_out is None else last_out - start)))
            t_, kind, frm, peer = nxt
            # a grant: the granter follows the grantee; a release: the releaser follows the one released to
            pair = (peer, frm)
            start, last_out, out_now = nxt[0], None, False
            nxt = next(ev, None)
        lead, fol = tr.get(pair[0]), tr.get(pair[1])
        if lead is None or fol is None:
            continue
        out_now = abs(separation_error(lead, fol, ld_mm, h_mm)) > band * ld_mm
        if out_now:
            last_out = t
        t_end = t
    segs.append((start, t_end, None if out_now else (0.0 if last_out is None else last_out - start)))
    return segs


if __name__ == "__main__":
    import sys
    if sys.argv[1:] in (["--help"], ["-h"]):
        print("usage: import lf_log (a module, for tools/exp/exp_001.py and tests/integration/it_lf.py)\n")
        print(__doc__)
        sys.exit(0)
    print("lf_log: a module to import (tools/log/lf_log.py --help)", file=sys.stderr)
    sys.exit(2)

#!/usr/bin/env python3
"""grid_log: what a grid run's log says, for paper 003's tests and experiment.

    camera_check(log)  -> per robot id and for the object: frames seen and the
                          worst / rms error of the camera against the truth at
                          the frame's time (position mm, heading deg), ids seen
                          that are not robots of the run, repeated ids in a frame
    robot_errors(log, far_mm=85)
                       -> the robots' camera poses against the truth, split:
                          per robot the poses within far_mm of its own true
                          position (count, rms and worst mm, heading median
                          and p95 deg), and the poses farther away (a wrong
                          robot named, or none near: count, and the first)
    tracks(log)        -> the true track of every robot and object, one point
                          per tick: {"R01": [(t_s, x_mm, y_mm, theta_rad), ...],
                          "objects": {1: [...]}}

    python3 tools/log/grid_log.py RUN_DIR     prints camera_check() as JSON

Truth comes from SIM_TICK (truth[] and objects[], the state at the tick's
utime); a camera frame's utime is the tick it was rendered at, so each pose
is compared with the truth of that very tick.
"""
import json
import math
import os
import sys

sys.path[:0] = [os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), d) for d in ("launch", "log", "bench")]
import lcmlog  # noqa: E402

SHAPE_RECTANGLE = 3


def _wrap_deg(a):
    return abs((math.degrees(a) + 180) % 360 - 180)


def camera_check(log):
    truth, objects, frames = {}, {}, []
    for m in lcmlog.messages(log, channels=("SIM_TICK", "CAMERA_POSES")):
        if m.msg is None:
            continue
        if m.channel == "SIM_TICK":
            truth[m.msg.utime] = {p.robot_id: (p.x_mm, p.y_mm, p.theta_rad) for p in m.msg.truth}
            objects[m.msg.utime] = {o.object_id: (o.x_mm, o.y_mm, o.theta_rad) for o in m.msg.objects}
        else:
            frames.append(m.msg)
    per, strangers, repeats = {}, 0, 0
    for f in frames:
        t, o = truth.get(f.utime), objects.get(f.utime)
        if t is None:
            continue
        ids = [p.robot_id for p in f.poses if p.robot_id]
        repeats += len(ids) - len(set(ids))
        for p in f.poses:
            if p.robot_id:
                if p.robot_id not in t:
                    strangers += 1
                    continue
                key, (x, y, th) = "R%02d" % p.robot_id, t[p.robot_id]
            elif p.shape == SHAPE_RECTANGLE and o:
                # the object's marker: its heading dot is toward the body's +x (its front end)
                key, (x, y, th) = "object", o[min(o)]
            else:
                continue
            e = per.setdefault(key, {"frames": 0, "worst_mm": 0.0, "sq_mm": 0.0, "worst_deg": 0.0})
            d = math.hypot(p.x_mm - x, p.y_mm - y)
            e["frames"] += 1
            e["worst_mm"] = max(e["worst_mm"], d)
            e["sq_mm"] += d * d
            if p.has_heading:
                e["worst_deg"] = max(e["worst_deg"], _wrap_deg(p.theta_rad - th))
    for e in per.values():
        e["rms_mm"] = math.sqrt(e.pop("sq_mm") / max(1, e["frames"]))
    return {"frames": len(frames), "markers": per, "unknown_ids": strangers, "repeated_ids": repeats}


def robot_errors(log, far_mm=85.0):
    truth, frames = {}, []
    for m in lcmlog.messages(log, channels=("SIM_TICK", "CAMERA_POSES")):
        if m.msg is None:
            continue
        if m.channel == "SIM_TICK":
            truth[m.msg.utime] = {p.robot_id: (p.x_mm, p.y_mm, p.theta_rad) for p in m.msg.truth}
        else:
            frames.append(m.msg)
    near, heads, far, first_far = {}, {}, 0, None
    for f in frames:
        t = truth.get(f.utime)
        for p in (f.poses if t else []):
            if not p.robot_id or p.robot_id not in t:
                continue
            x, y, th = t[p.robot_id]
            d, key = math.hypot(p.x_mm - x, p.y_mm - y), "R%02d" % p.robot_id
            if d > far_mm:
                far += 1
                first_far = first_far or {"t_s": f.utime * 1e-6, "robot": key, "camera_mm": [p.x_mm, p.y_mm],
                                          "truth_mm": [x, y]}
                continue
            near.setdefault(key, []).append(d)
            if p.has_heading:
                heads.setdefault(key, []).append(_wrap_deg(p.theta_rad - th))
    out = {}
    for key, ds in near.items():
        h = sorted(heads.get(key, [])) or [float("nan")]
        out[key] = {"poses": len(ds), "rms_mm": math.sqrt(sum(d * d for d in ds) / len(ds)), "worst_mm": max(ds),
                    "heading_median_deg": h[len(h) // 2], "heading_p95_deg": h[int(0.95 * (len(h) - 1))]}
    return {"robots": out, "far": far, "far_mm": far_mm, "first_far": first_far}


def tracks(log):
    out = {"objects": {}}
    for m in lcmlog.messages(log, channels=("SIM_TICK",)):
        if m.msg is None or m.msg.tick < 0:
            continue
        t = m.msg.utime * 1e-6
        for p in m.msg.truth:
            out.setdefault("R%02d" % p.robot_id, []).append((t, p.x_mm, p.y_mm, p.theta_rad))
        for o in m.msg.objects:
            out["objects"].setdefault(o.object_id, []).append((t, o.x_mm, o.y_mm, o.theta_rad))
    return out


if __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0 if sys.argv[1:] in (["-h"], ["--help"]) else 2)
    log = os.path.join(sys.argv[1], "bus.lcmlog")
    if not os.path.exists(log):
        sys.exit("grid_log: %s: no such log" % log)
    print(json.dumps(camera_check(log), indent=1))

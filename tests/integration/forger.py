#!/usr/bin/env python3
"""An attacker on a run's bus (the integration tests of it_trust.py): it reads
the run's id from the run's own SIM_TICKs, as anyone who listens can, and
publishes well-formed messages with it.

    build/venv/bin/python tests/integration/forger.py URL MODE [--key FILE --as SENDER]

MODE:
  status   every robot's STATUS_Rnn claiming all its tasks done (tasks_done
           from --tasks, default 2,1 for robots 1,2) at its true start pose,
           on ticks 2..9
  ack      SIM_ACK_CC with FLAG_DONE on every tick from 2 (also the ticks
           the command center does not ack)
  pause    SIM_CONTROL pause (run_id of the run) at tick 3, then silence
  tick     for ticks 5..7, SIM_TICK k+1 ahead of the arena: the same
           message with every robot's encoders advanced and the truth moved
  garbage  the same as status, plus bytes that do not decode, on STATUS_R01
  formation  a FORMATION_CMD numbered far ahead (seq 30000) that the robots
           refuse (n_slots 0, robot_id 300), at tick 100
  fix      POSE_FIX_R01 at (3e38, 3e38) mm, heading 3e38 rad, on ticks 50..59
  requests 400 valid TASK_REQUESTs for robot 1 (stop 10 ms each) from tick 2,
           0.5 ms apart (a burst the receiver's socket buffer holds on a
           loaded machine: all 400 at once lost 234 in a CI run), signed
           (with --key and --as CTL_x) as a controller may send them
  owner    as a participant that owns neither: RADIO_R01 (robot 1's broadcast)
           and SIM_ACK_<the robots' process> with robot 1 at full duty, on
           every tick from 2 (with --key and --as CC: signed, but not the
           owner's)
With --key and --as it signs what it sends with that key as SENDER and seq
numbers far above any real sender's (an insider who has the key: the
verdict from the truth must still hold). Prints "ready" once subscribed,
then at the end (SIM_TICK -1 or 60 s) JSON {"sent": {channel: n}}.
"""
import argparse
import json
import os
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "build", "lcmtypes", "python"))
sys.path.insert(0, os.path.join(ROOT, "tools", "launch"))
import busauth  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("url")
    ap.add_argument("mode", choices=["status", "ack", "pause", "tick", "garbage", "fix", "owner",
                                           "formation", "requests"])
    ap.add_argument("--robots-process", default="R01-R02", help="owner mode: the robots' ack channel's name")
    ap.add_argument("--key", help="sign with this run key file, or the newest run.key under this runs folder "
                                  "(read at the first tick: the launcher makes it before any process starts)")
    ap.add_argument("--as", dest="sender", default="R01-R02", help="the sender name to sign as")
    ap.add_argument("--tasks", default="1:2,2:1", help="robot:tasks_done claimed (status mode)")
    a = ap.parse_args()
    import lcm
    from ftb import formation_cmd_t, motor_cmd_t, task_request_t, pose_fix_t, radio_msg_t, robot_status_t, sim_ack_t, sim_control_t, sim_tick_t
    lc = lcm.LCM(a.url)
    key = [None]
    signer = [None]
    claims = {int(k): int(v) for k, v in (x.split(":") for x in a.tasks.split(","))}
    sent = {}
    done = [False]

    def pub(ch, data):
        if signer[0]:
            data = signer[0].sign(ch, data)
        lc.publish(ch, data)
        sent[ch] = sent.get(ch, 0) + 1

    def on_tick(ch, data):
        try:
            m = sim_tick_t.decode(busauth.payload_of(data))
        except Exception:
            return
        if m.tick < 0:
            done[0] = True
            return
        if a.key and signer[0] is None:   # the run's id, from its own tick
            path = a.key
            if os.path.isdir(path):
                keys = [os.path.join(path, d, "run.key") for d in os.listdir(path)]
                keys = [k for k in keys if os.path.exists(k)]
                path = max(keys, key=os.path.getmtime) if keys else None
            key[0] = busauth.read_key(path) if path else None
            signer[0] = busauth.Signer(key[0], m.run_id, a.sender)
            signer[0].seq = 1 << 60
        if a.mode in ("status", "garbage") and 2 <= m.tick <= 9:
            for t in m.truth:
                s = robot_status_t()
                s.utime, s.robot_id = m.utime, t.robot_id
                s.tasks_done = claims.get(t.robot_id, 0)
                s.next_task_seq = s.tasks_done
                s.x_mm, s.y_mm, s.theta_rad = t.x_mm, t.y_mm, t.theta_rad
                pub("STATUS_R%02d" % t.robot_id, s.encode())
            if a.mode == "garbage":
                pub("STATUS_R01", bytes([m.tick]) * 17)
        if a.mode == "ack" and m.tick >= 2:
            k = sim_ack_t()
            k.utime, k.run_id, k.tick, k.flags = m.utime, m.run_id, m.tick, k.FLAG_DONE
            k.n_robots, k.robot_ids, k.motors = 0, [], []
            pub("SIM_ACK_CC", k.encode())
        if a.mode == "pause" and m.tick == 3 and "SIM_CONTROL" not in sent:
            c = sim_control_t()
            c.utime, c.run_id, c.action, c.speed = 0, m.run_id, c.ACTION_PAUSE, 0.0
            pub("SIM_CONTROL", c.encode())
        if a.mode == "formation" and m.tick == 100:
            f = formation_cmd_t()
            f.utime, f.seq, f.target_id, f.formation, f.n_slots = m.utime, 30000, 1, 3, 0
            f.robot_id, f.forward_mm, f.left_mm, f.net = [300] + [0] * 7, [0] * 8, [0] * 8, [0] * 8
            pub("FORMATION_CMD", f.encode())
        if a.mode == "requests" and m.tick == 2:
            for _ in range(400):
                r = task_request_t()
                r.utime, r.run_id, r.robot_id, r.kind, r.value, r.speed_mm_s = m.utime, m.run_id, 1, 3, 10.0, 0.0
                pub("TASK_REQUEST", r.encode())
                time.sleep(0.0005)
        if a.mode == "fix" and 50 <= m.tick <= 59:
            f = pose_fix_t()
            f.utime, f.ref_utime, f.x_mm, f.y_mm, f.theta_rad, f.has_heading = m.utime, m.utime, 3e38, 3e38, 3e38, 1
            pub("POSE_FIX_R01", f.encode())
        if a.mode == "owner" and m.tick >= 2:
            r = radio_msg_t()
            r.utime, r.from_id, r.seq = m.utime, 1, m.tick
            pub("RADIO_R01", r.encode())
            k = sim_ack_t()
            k.utime, k.run_id, k.tick, k.flags, k.n_robots, k.robot_ids = m.utime, m.run_id, m.tick, 0, 1, [1]
            mc = motor_cmd_t()
            mc.utime, mc.duty_left_permille, mc.duty_right_permille = m.utime, 1000, -1000
            k.motors = [mc]
            pub("SIM_ACK_" + a.robots_process, k.encode())
        if a.mode == "tick" and 5 <= m.tick <= 7:
            f = sim_tick_t.decode(busauth.payload_of(data))
            f.tick, f.utime = m.tick + 1, m.utime + m.period_us
            for r in f.robots:
                r.encoder.left_ticks = (r.encoder.left_ticks + 500) % 65536
                r.encoder.right_ticks = (r.encoder.right_ticks + 100) % 65536
                r.encoder.utime = f.utime
            for t in f.truth:
                t.x_mm += 100.0
            pub("SIM_TICK", f.encode())

    lc.subscribe("SIM_TICK", on_tick)
    print("ready", flush=True)
    end = time.time() + 60
    while time.time() < end and not done[0]:
        lc.handle_timeout(100)
    print(json.dumps({"sent": sent}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""A stand-in for the robot processes and the command center, to drive the
real arena over real LCM in lockstep (integration tests of the arena's
radio medium and input checks).

    build/venv/bin/python tests/integration/lockstep_peer.py URL IDS [--radio] [--hostile]

IDS is a comma list of the scenario's robot ids. Each robot stands still
(duty 0) and acks on SIM_ACK_Rnn; the command center acks on SIM_ACK_CC
every tick. With --radio every robot broadcasts a KIND_STATE radio_msg_t on
RADIO_Rnn every tick from tick 1 (seq = tick), before its ack, as the robot
port does. With --hostile it also sends, every tick, what the arena must
refuse: a motor command for robot 1 at full duty on SIM_ACK_EVIL and inside
SIM_ACK_CC, an ack with another run_id, an ack from the future, a duty out of
range, and radio messages with NaN, a from_id that does not match the
channel and a sender that is not in the scenario.

At tick -1 it prints JSON: {"ticks": n, "rx": {"from-to": [[seq, tick heard], ...]},
"truth_first": {...}, "truth_last": {...}} (robot id -> [x, y]).
"""
import json
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "build", "lcmtypes", "python"))
import lcm  # noqa: E402
from ftb import motor_cmd_t, radio_msg_t, sim_ack_t, sim_tick_t  # noqa: E402


def ack(tick, utime, run_id, ids, duty=0, flags=0):
    a = sim_ack_t()
    a.utime, a.run_id, a.tick, a.flags = utime, run_id, tick, flags
    a.n_robots = len(ids)
    a.robot_ids = list(ids)
    a.motors = []
    for _ in ids:
        m = motor_cmd_t()
        m.utime, m.duty_left_permille, m.duty_right_permille = utime, duty, duty
        a.motors.append(m)
    return a.encode()


def radio(rid, seq, utime, x=0.0, from_id=None):
    m = radio_msg_t()
    m.utime, m.from_id, m.seq, m.kind = utime, rid if from_id is None else from_id, seq % 32768, 1
    m.x_mm, m.y_mm, m.theta_rad, m.v_mm_s, m.w_rad_s = x, 0.0, 0.0, 0.0, 0.0
    m.formation, m.slot, m.role, m.peer_id, m.arg = 0, -1, 0, 0, 0
    return m.encode()


def main():
    if len(sys.argv) < 3 or "--help" in sys.argv:
        print(__doc__.strip())
        sys.exit(0 if "--help" in sys.argv else 2)
    url, ids = sys.argv[1], [int(x) for x in sys.argv[2].split(",")]
    use_radio, hostile = "--radio" in sys.argv, "--hostile" in sys.argv
    lc = lcm.LCM(url)
    state = {"last": -2, "rx": {}, "ticks": 0, "first": None, "truth": None, "done": False}

    def on_tick(channel, data):
        m = sim_tick_t.decode(data)
        truth = {str(t.robot_id): [t.x_mm, t.y_mm] for t in m.truth}
        if m.tick == -1:
            state["truth"], state["done"] = truth, True
            return
        if m.tick == state["last"]:
            # a repeat: answer with the same acks, no new work
            for rid in ids:
                lc.publish("SIM_ACK_R%02d" % rid, ack(m.tick, m.utime, m.run_id, [rid]))
            lc.publish("SIM_ACK_CC", ack(m.tick, m.utime, m.run_id, []))
            return
        state["last"] = m.tick
        state["ticks"] += 1
        if state["first"] is None:
            state["first"] = truth
        for rx in m.radio:
            for to in [m.robots[i].robot_id for i in range(m.n_robots) if (rx.to_mask[i // 16] & 0xffff) >> (i % 16) & 1]:
                state["rx"].setdefault("%d-%d" % (rx.msg.from_id, to), []).append([rx.msg.seq, m.tick])
        if use_radio and m.tick >= 1:
            for rid in ids:
                lc.publish("RADIO_R%02d" % rid, radio(rid, m.tick, m.utime))
        if hostile and m.tick >= 1:
            lc.publish("SIM_ACK_EVIL", ack(m.tick, m.utime, m.run_id, [ids[0]], duty=1000))
            lc.publish("SIM_ACK_CC", ack(m.tick, m.utime, m.run_id, [ids[0]], duty=1000))
            lc.publish("SIM_ACK_R%02d" % ids[0], ack(m.tick, m.utime, m.run_id + 1, [ids[0]], duty=1000))
            lc.publish("SIM_ACK_R%02d" % ids[0], ack(m.tick + 5, m.utime, m.run_id, [ids[0]], duty=1000))
            lc.publish("SIM_ACK_R%02d" % ids[0], ack(m.tick, m.utime, m.run_id, [ids[0]], duty=5000))
            lc.publish("RADIO_R%02d" % ids[0], radio(ids[0], m.tick + 20000, m.utime, x=math.nan))
            lc.publish("RADIO_R%02d" % ids[0], radio(ids[0], m.tick + 20000, m.utime, from_id=ids[-1]))
            lc.publish("RADIO_R98", radio(98, m.tick, m.utime))
        for rid in ids:
            lc.publish("SIM_ACK_R%02d" % rid, ack(m.tick, m.utime, m.run_id, [rid]))
        lc.publish("SIM_ACK_CC", ack(m.tick, m.utime, m.run_id, []))

    lc.subscribe("SIM_TICK", on_tick)
    idle = 0
    while not state["done"] and idle < 150:   # 15 s without a tick: the arena is gone
        idle = 0 if lc.handle_timeout(100) > 0 else idle + 1
    print(json.dumps({"ticks": state["ticks"], "rx": state["rx"], "truth_first": state["first"],
                      "truth_last": state["truth"]}))


if __name__ == "__main__":
    main()

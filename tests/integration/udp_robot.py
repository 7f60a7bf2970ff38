#!/usr/bin/env python3
"""A pretend Wi-Fi robot and command center for serial-bridge --udp (the
integration test test_udp_bridge in it_robot.py): the robot side is a UDP
socket sending frames (proto/avr_frame.h) as an ESP8266 modem
would; the bus side is LCM.

    build/venv/bin/python tests/integration/udp_robot.py BRIDGE_PORT LCM_URL

Sends robot 5's status in a frame, then the same with a broken checksum;
publishes three TASK_R05, then a FORMATION_CMD (every robot's); prints JSON:
{"statuses": [[robot_id, utime], ...], "tasks_back": [[ok byte for byte,
arrival s], ...], "formation_back": ok byte for byte as frame channel 4}.
"""
import json
import os
import select
import socket
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "build", "lcmtypes", "python"))


def frame(ch, payload):
    """avr_frame.h: 0xA5, channel, length, payload, c1, c2 (sums mod 256 over channel..payload)."""
    c1 = c2 = 0
    out = bytes([0xA5, ch, len(payload)]) + payload
    for b in out[1:]:
        c1 = (c1 + b) & 0xFF
        c2 = (c2 + c1) & 0xFF
    return out + bytes([c1, c2])


def main():
    if len(sys.argv) != 3 or "--help" in sys.argv:
        print(__doc__.strip().splitlines()[0] + "\nusage: udp_robot.py BRIDGE_PORT LCM_URL")
        return 0 if "--help" in sys.argv else 2
    import lcm
    from ftb.robot_status_t import robot_status_t
    from ftb.task_t import task_t
    from ftb.formation_cmd_t import formation_cmd_t
    port, url = int(sys.argv[1]), sys.argv[2]
    robot = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    robot.bind(("127.0.0.1", 0))
    lc = lcm.LCM(url)
    heard = []
    lc.subscribe("STATUS_R05", lambda ch, data: heard.append(robot_status_t.decode(data)))
    st = robot_status_t()
    st.utime, st.robot_id, st.next_task_seq = 1230000, 5, 2
    robot.sendto(frame(1, st.encode()), ("127.0.0.1", port))
    bad = bytearray(frame(1, st.encode()))
    bad[-1] ^= 0xFF                                  # a broken checksum: the bridge drops it
    robot.sendto(bytes(bad), ("127.0.0.1", port))
    t0 = time.monotonic()
    while time.monotonic() - t0 < 1.5:
        lc.handle_timeout(100)
    tasks = []
    for seq in range(3):
        t = task_t()
        t.utime, t.seq, t.kind, t.arg = 2000000 + seq, seq, task_t.KIND_STRAIGHT, 100
        tasks.append(t.encode())
        lc.publish("TASK_R05", tasks[-1])
    back = []
    t0 = time.monotonic()
    while len(back) < 3 and time.monotonic() - t0 < 3:
        if select.select([robot], [], [], 0.1)[0]:
            data, _ = robot.recvfrom(2048)
            back.append([data == frame(0, tasks[len(back)]), time.monotonic()])
    f = formation_cmd_t()
    f.utime = 2100000
    lc.publish("FORMATION_CMD", f.encode())
    formation = False
    if select.select([robot], [], [], 2.0)[0]:
        data, _ = robot.recvfrom(2048)
        formation = data == frame(4, f.encode())   # HAL_CH_FORMATION, the table's fifth row
    print(json.dumps({"statuses": [[m.robot_id, m.utime] for m in heard], "tasks_back": back,
                      "formation_back": formation}))
    return 0


if __name__ == "__main__":
    sys.exit(main())

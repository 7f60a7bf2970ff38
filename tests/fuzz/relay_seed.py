#!/usr/bin/env python3
"""relay_seed: a valid input for tests/fuzz/fuzz_relay.c on stdout: the bridge's
heartbeat, a good task frame on R01/task, R01's status and broadcast on the
UART (selector and length bytes as fuzz_relay.c reads them).
    relay_seed.py BUILD/lcmtypes/python > seed.bin"""
import sys

sys.path.insert(0, sys.argv[1])
from ftb import radio_msg_t, robot_status_t, task_t  # noqa: E402


def frame(ch, p):
    c1 = c2 = 0
    for b in bytes([ch, len(p)]) + p:
        c1 = (c1 + b) & 0xFF
        c2 = (c2 + c1) & 0xFF
    return bytes([0xA5, ch, len(p)]) + p + bytes([c1, c2])


def chunk(dest, data, step=1):
    """dest 0..6: fuzz_relay.c's topics[dest], 7: the UART; step x 50 ms before it"""
    return bytes([(step << 4) | dest, len(data)]) + data


t = task_t()
t.utime, t.seq, t.kind, t.arg = 1000, 0, task_t.KIND_STRAIGHT, 100
s = robot_status_t()
s.utime, s.robot_id = 100000, 1
m = radio_msg_t()
m.from_id, m.kind = 1, radio_msg_t.KIND_STATE
sys.stdout.buffer.write(chunk(4, b"\x00" * 8) + chunk(0, frame(0, t.encode())) + chunk(7, frame(1, s.encode()))
                        + chunk(7, frame(3, m.encode()), 12) + chunk(4, b"\x00" * 8))

#!/usr/bin/env python3
"""fuzz_viewer_request: the viewer's request checks (tools/viewer/request.py)
on mutated requests: every outcome is a control (a dict whose fields have
the types its action names) or RequestError with a 4xx code and a message,
never another exception; and nothing without the page's token, JSON and the
viewer's own Host and Origin is ever taken.

    python3 tests/fuzz/fuzz_viewer_request.py [N]   (N mutated requests, default 20000; fixed seed)
"""
import os
import random
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools", "viewer"))
from request import ACTIONS, RequestError, own_hosts, parse_control  # noqa: E402

TOKEN = "0123456789abcdef0123456789abcdef"
HOSTS = own_hosts("127.0.0.1", 8765)
SEEDS = [b'{"action": "pause"}', b'{"action": "speed", "speed": 2.5}', b'{"action": "formation", "shape": "wedge"}',
         b'{"action": "task", "robot": 1, "kind": "straight", "value": 300, "speed_mm_s": 0}',
         b'{"action": "seek", "t_s": 1}', b'{"action": [[[[]]]]}', b'{"a": {"b": 1}}', b"[" * 50]
PIECES = [b"{", b"}", b"[", b"]", b'"', b"\\", b",", b":", b"1e999", b"-0", b"NaN", b"true", b"null",
          b'"action"', b'"task"', b"\xff", b"\x00", b"9" * 40]


def mutate(rng, data):
    data = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        op = rng.randrange(4)
        at = rng.randint(0, len(data))
        if op == 0 and data:
            data[rng.randrange(len(data))] = rng.randrange(256)
        elif op == 1:
            data[at:at] = rng.choice(PIECES)
        elif op == 2 and data:
            del data[at:at + rng.randint(1, 8)]
        else:
            data[at:at] = data[:rng.randint(0, 64)]
    return bytes(data[:6000])


def headers(rng):
    h = {"Host": "127.0.0.1:8765", "Content-Type": "application/json", "X-FTB-Token": TOKEN}
    r = rng.randrange(10)
    if r == 0:
        h["Origin"] = rng.choice(["http://evil.example", "http://127.0.0.1:8765", "null", ""])
    elif r == 1:
        h["Content-Type"] = rng.choice(["text/plain", "application/json; charset=utf-8", "", "APPLICATION/JSON"])
    elif r == 2:
        h["X-FTB-Token"] = rng.choice(["", TOKEN[:-1], TOKEN + "0", "\u00e9" * 32])
    elif r == 3:
        h["Host"] = rng.choice(["evil.example:8765", "localhost:8765", "127.0.0.1:80", ""])
    return h


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 and sys.argv[1].isdigit() else 20000
    if sys.argv[1:2] in (["--help"], ["-h"]):
        print(__doc__.strip())
        return 0
    rng = random.Random(21)
    taken = refused = 0
    for i in range(n):
        h = headers(rng)
        body = rng.choice(SEEDS)
        if rng.random() < 0.7:
            body = mutate(rng, body)
        try:
            req = parse_control(h, body, TOKEN, HOSTS)
        except RequestError as e:
            assert 400 <= e.code < 500 and e.message, (e.code, e.message)
            refused += 1
            continue
        # taken: the page's own headers, and typed fields only
        assert h["Host"] in HOSTS and h.get("Origin") in (None, "http://" + h["Host"]), h
        assert h["X-FTB-Token"] == TOKEN and h["Content-Type"].split(";")[0].strip().lower() == "application/json"
        fields = ACTIONS[req["action"]]
        for k, v in req.items():
            assert k == "action" or k in fields, (k, req)
            assert not isinstance(v, (list, dict)), req
        taken += 1
    print("fuzz_viewer_request: %d requests, %d taken, %d refused with a 4xx, no other exception" % (n, taken, refused))
    return 0


if __name__ == "__main__":
    sys.exit(main())

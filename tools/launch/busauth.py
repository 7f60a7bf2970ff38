"""The run's message signatures on the Python side (the C side and the format:
common/bus_auth.h; docs/architecture.md, "Signed messages").

Every message a participant publishes is its LCM encoding followed by a
40-byte trailer: b"FTS1", the sender's name (12 bytes, NUL-padded), a
big-endian u64 sequence number and a 16-byte keyed BLAKE2b MAC (the same
function as libsodium's crypto_generichash) over b"FTS1", the run id (i64,
big-endian), the channel and a NUL, the sender field, the sequence number
and the payload. lcm-gen's decoders ignore the trailer, so old and new logs
decode alike.

    key = busauth.read_key(run_dir)            # run.key (mode 0600), or None
    s = busauth.Signer(key, run_id, "CTL_VIEWER")
    lc.publish(channel, s.sign(channel, msg.encode()))
    v = busauth.Verifier(key, run_id)
    payload, sender, seq = v.check(channel, data)    # raises BadMessage(reason, detail)
"""
import hashlib
import hmac
import os
import struct

MAGIC = b"FTS1"
SENDER_LEN = 12
MAC_LEN = 16
KEY_LEN = 32
TRAILER_LEN = 4 + SENDER_LEN + 8 + MAC_LEN
KEY_FILE = "run.key"


class BadMessage(Exception):
    """reason: 'unsigned', 'bad signature', 'replayed' or "not the channel's owner"; detail: why."""

    def __init__(self, reason, detail):
        Exception.__init__(self, "%s: %s" % (reason, detail))
        self.reason, self.detail = reason, detail


def new_key_file(run_dir):
    """Make run_dir/run.key: 32 random bytes as 64 hex digits, mode 0600 from the start.
    Returns its path."""
    path = os.path.join(run_dir, KEY_FILE)
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    with os.fdopen(fd, "w") as f:
        f.write(os.urandom(KEY_LEN).hex() + "\n")
    return path


def read_key(run_dir_or_file):
    """The key of a run folder (or a key file), or None if it has none (an older run)."""
    path = run_dir_or_file
    if os.path.isdir(path):
        path = os.path.join(path, KEY_FILE)
    try:
        with open(path) as f:
            text = f.read().strip()
    except FileNotFoundError:
        return None
    key = bytes.fromhex(text)
    if len(key) != KEY_LEN:
        raise ValueError("%s: not %d hex digits" % (path, 2 * KEY_LEN))
    return key


def mac(key, run_id, channel, sender_field, seq, payload):
    h = hashlib.blake2b(key=key, digest_size=MAC_LEN)
    h.update(MAGIC)
    h.update(struct.pack(">q", run_id))
    h.update(channel.encode() + b"\0")
    h.update(sender_field)
    h.update(struct.pack(">Q", seq))
    h.update(payload)
    return h.digest()


def trailer(key, run_id, channel, sender, seq, payload):
    field = sender.encode()[:SENDER_LEN].ljust(SENDER_LEN, b"\0")
    return MAGIC + field + struct.pack(">Q", seq) + mac(key, run_id, channel, field, seq, payload)


def payload_of(data):
    """The LCM payload of a message, signed or not (for readers of logs that
    want the exact bytes; the decoders do not need this)."""
    if len(data) >= TRAILER_LEN and data[-TRAILER_LEN:-TRAILER_LEN + 4] == MAGIC:
        return data[:-TRAILER_LEN]
    return data


def parse(data):
    """(payload, sender, seq, mac) of a signed message, or None."""
    if len(data) < TRAILER_LEN or data[-TRAILER_LEN:-TRAILER_LEN + 4] != MAGIC:
        return None
    t = data[-TRAILER_LEN:]
    sender = t[4:4 + SENDER_LEN]
    seq = struct.unpack(">Q", t[4 + SENDER_LEN:12 + SENDER_LEN])[0]
    return data[:-TRAILER_LEN], sender, seq, t[-MAC_LEN:]


def owners_from(text):
    """FTB_ACK_OWNERS ("R01-R02=1,2;R03=3") as {robot id: process name}."""
    out = {}
    for part in (text or "").split(";"):
        name, _, ids = part.partition("=")
        for i in ids.split(","):
            if i.strip().isdigit():
                out[int(i)] = name
    return out


def _hosts(sender, rid, owners):
    if owners:
        return owners.get(rid) == sender
    parts = sender.split("-")
    try:
        if len(parts) == 1 and parts[0][:1] == "R":
            return int(parts[0][1:]) == rid
        if len(parts) == 2 and parts[0][:1] == "R" and parts[1][:1] == "R":
            return int(parts[0][1:]) <= rid <= int(parts[1][1:])
    except ValueError:
        pass
    return False


def owner_ok(channel, sender, owners=None):
    """bus_auth_owner_ok() of common/bus_auth.c, the same rules (keep the two alike)."""
    ctl = sender.startswith("CTL_")
    if channel in ("SIM_TICK", "SIM_VALIDATOR"):
        return sender == "ARENA"
    if channel == "SIM_CONTROL":
        return sender == "ARENA" or ctl
    if channel.startswith("SIM_ACK_"):
        return channel[8:] == sender
    for prefix in ("STATUS_R", "RADIO_R"):
        if channel.startswith(prefix):
            tail = channel[len(prefix):]
            return tail.isdigit() and 1 <= int(tail) <= 255 and _hosts(sender, int(tail), owners)
    for prefix in ("TASK_R", "POSE_FIX_R"):
        tail = channel[len(prefix):]
        if channel.startswith(prefix) and tail.isdigit() and 1 <= int(tail) <= 255:
            return sender == "CC"
    if channel == "FORMATION_CMD":
        return sender == "CC" or ctl
    if channel == "TASK_REQUEST":
        return ctl
    if channel.startswith("CAMERA_"):
        return sender in ("CAMERA", "TRACKER")
    return True


class Signer:
    """Signs as one sender of one run (key None: passes messages through unsigned)."""

    def __init__(self, key, run_id, sender):
        self.key, self.run_id, self.sender, self.seq = key, run_id, sender, 0

    def sign(self, channel, payload):
        if self.key is None:
            return payload
        self.seq += 1
        return payload + trailer(self.key, self.run_id, channel, self.sender, self.seq, payload)


class Verifier:
    """Checks signature and replay (key None: takes everything). The owner rules are the C side's
    (bus_auth_owner_ok); a Python reader needs only those of the channels it reads, in owner_ok."""

    def __init__(self, key, run_id, owner_ok=None):
        self.key, self.run_id, self.owner_ok = key, run_id, owner_ok
        self.last = {}
        self.dropped = {}     # (channel, reason) -> count

    def check(self, channel, data):
        if self.key is None:
            return data, "", 0
        try:
            p = parse(data)
            if p is None:
                raise BadMessage("unsigned", "%d bytes without a trailer" % len(data))
            payload, field, seq, got = p
            if not hmac.compare_digest(got, mac(self.key, self.run_id, channel, field, seq, payload)):
                raise BadMessage("bad signature", "%d bytes, the MAC does not match this run's key" % len(data))
            sender = field.rstrip(b"\0").decode("ascii", "replace")
            if self.owner_ok and not self.owner_ok(channel, sender):
                raise BadMessage("not the channel's owner", "from %s, which does not own %s" % (sender, channel))
            last = self.last.get((sender, channel), 0)
            if seq <= last:
                raise BadMessage("replayed", "seq %d from %s, last taken %d" % (seq, sender, last))
            self.last[(sender, channel)] = seq
            return payload, sender, seq
        except BadMessage as e:
            k = (channel, e.reason)
            self.dropped[k] = self.dropped.get(k, 0) + 1
            raise


if __name__ == "__main__":
    import sys
    if sys.argv[1:] in (["--help"], ["-h"]):
        print("usage: busauth.py (a module: import busauth; the run's message signatures)\n" + __doc__)
        sys.exit(0)
    print("busauth: a module to import (tools/launch/busauth.py --help)", file=sys.stderr)
    sys.exit(2)

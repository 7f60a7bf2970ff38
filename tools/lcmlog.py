"""Minimal reader of the LCM log file format (standard library only), for
tools that must not depend on the lcm Python package (the launcher).

Format (LCM's eventlog): each event is a big-endian header
    uint32 sync 0xEDA1DA01, int64 event number, int64 timestamp [us],
    int32 channel length, int32 data length
followed by the channel name and the data. A truncated last event (a run
that was killed) ends the iteration; bytes that are not an event raise
LogError naming the file and offset.
"""
import struct

SYNC = 0xEDA1DA01
HEADER = struct.Struct(">IqqII")


class LogError(Exception):
    pass


def events(path):
    """Yield (event_number, timestamp_us, channel, data) for each whole event."""
    with open(path, "rb") as f:
        offset = 0
        while True:
            head = f.read(HEADER.size)
            if len(head) < HEADER.size:
                return
            sync, num, ts, clen, dlen = HEADER.unpack(head)
            if sync != SYNC:
                raise LogError("%s: offset %d: not an LCM log event (sync 0x%08x)" % (path, offset, sync))
            body = f.read(clen + dlen)
            if len(body) < clen + dlen:
                return
            yield num, ts, body[:clen].decode("utf-8", "replace"), body[clen:]
            offset += HEADER.size + clen + dlen


def channel_counts(path):
    counts = {}
    for _, _, ch, _ in events(path):
        counts[ch] = counts.get(ch, 0) + 1
    return counts

#!/usr/bin/env python3
"""lcmlog: the one reader of a run's LCM log (runs/<run>/bus.lcmlog).

Raw events need the standard library only (the launcher uses them):

    events(path)         -> (event_number, log_utime, channel, data) per whole event
    channel_counts(path) -> {channel: number of events}

Decoded messages need the Python types that lcm-gen writes into
build/lcmtypes/python (`make build` makes them); a message is decoded by
its type fingerprint, so any channel works:

    messages(path, channels=None) -> Message(channel, log_utime, msg) per event;
                                     msg is None if no type of ours matches
    by_channel(path)              -> {channel: [msg, ...]}
    rows(path, channel)           -> [{column: value}, ...] flattened as for CSV
                                     (see flatten(); for pandas.DataFrame)

Flattening (the same for `make export`): scalars give a column each, a
nested struct gives "field.sub" columns, a fixed or variable array of
numbers gives "field.0", "field.1", ...; the struct arrays sized by
n_robots (SIM_TICK's robots[] and truth[], an ack's robot_ids[] and
motors[]) are spread over one row per robot, so a message with 3 robots
gives 3 rows (and one with none, a command center's ack, one row). Other
arrays of structs (SIM_TICK's radio[] and objects[], CAMERA_POSES' poses[])
are tables of their own (side_tables()), one row per element keyed by the
message's position in its channel. Byte arrays (an image) are left out.
Units come from the field comments of lcmtypes/*.lcm ("[mm]"), else from
the field's name (duty_right_permille: 1/1000): units().

A log cut off mid-event (a killed run) ends at its last whole event; bytes
that are not an event raise LogError naming the file and offset.
"""
import collections
import glob
import importlib
import os
import re
import struct
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LCM_DIR = os.path.join(ROOT, "lcmtypes")
PY_TYPES = os.path.join(ROOT, "build", "lcmtypes", "python")

SYNC = 0xEDA1DA01
HEADER = struct.Struct(">IqqII")
ROW_DIM = "n_robots"    # arrays of this length are spread over one row per robot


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


# ---- the message definitions (lcmtypes/*.lcm): fields, array sizes, units ----

Field = collections.namedtuple("Field", "type name dims unit")   # dims: [] or ["n_robots"] / ["3"]
_FIELD = re.compile(r"^\s*([A-Za-z_][\w.]*)\s+([A-Za-z_]\w*)\s*((?:\[[^\]]+\])*)\s*;\s*(?://(.*))?$")
_CONT = re.compile(r"^\s*//(.*)$")
_schema = None


def schema():
    """{type name: [Field, ...]} in declaration order, from lcmtypes/*.lcm."""
    global _schema
    if _schema is None:
        _schema = {}
        for path in sorted(glob.glob(os.path.join(LCM_DIR, "*.lcm"))) + \
                sorted(glob.glob(os.path.join(LCM_DIR, "legacy", "*.lcm"))):   # older logs' shapes
            name, fields, last = None, [], None
            for line in open(path):
                m = re.match(r"^\s*struct\s+(\w+)", line)
                if m:
                    name = m.group(1)
                    continue
                m = _FIELD.match(line)
                if name and m and m.group(1) != "const":
                    dims = re.findall(r"\[([^\]]+)\]", m.group(3))
                    last = [m.group(1).split(".")[-1], m.group(2), [d.strip() for d in dims], m.group(4) or ""]
                    fields.append(last)
                    continue
                m = _CONT.match(line)
                if last is not None and m and line.startswith(" " * 8):   # a field comment's next line
                    last[3] += " " + m.group(1)
                else:
                    last = None
            if name:
                _schema[name] = [Field(t, n, d, _unit(c, n)) for t, n, d, c in fields]
    return _schema


# A unit stated by the name alone (the house rule: units in names), for a
# field whose comment gives none: duty_right_permille -> 1/1000.
NAME_UNITS = (("_mm_s", "mm/s"), ("_rad_s", "rad/s"), ("_permille", "1/1000"), ("_mm", "mm"),
              ("_mrad", "mrad"), ("_rad", "rad"), ("_deg", "deg"), ("_ms", "ms"), ("_us", "us"),
              ("_px", "px"), ("_ticks", "ticks"), ("utime", "us"))


def _unit(comment, name=""):
    units = []
    for u in re.findall(r"\[([^\]]+)\]", comment):
        # [range ..], [finite], [one of ..], [max N]: the field checks of
        # proto/msggen.py, not units
        if re.match(r"(range|finite|one of|max)\b", u):
            continue
        if u not in units:
            units.append(u)
    if not units:
        units = [u for suffix, u in NAME_UNITS if name.endswith(suffix)][:1]
    return "|".join(units)      # task_t.arg: "mm|mrad|ms", by kind


def units():
    """{type name: {field: unit}}; "" where the definition states none."""
    return {t: {f.name: f.unit for f in fs} for t, fs in schema().items()}


# ---- decoding ----

Message = collections.namedtuple("Message", "channel log_utime msg")
_types = None


def types():
    """{8-byte fingerprint: generated class} of every type of ours."""
    global _types
    if _types is None:
        if PY_TYPES not in sys.path:
            sys.path.insert(0, PY_TYPES)
        _types = {}
        for name in schema():
            try:
                cls = getattr(importlib.import_module("ftb." + name), name)
            except ImportError as e:
                raise LogError("%s: no generated Python type %s (run make build): %s" % (PY_TYPES, name, e))
            _types[cls._get_packed_fingerprint()] = cls
    return _types


def decode(data):
    """The message of ours in data, or None (another type, or damaged bytes)."""
    cls = types().get(data[:8])
    if cls is None:
        return None
    try:
        return cls.decode(data)
    except (ValueError, struct.error, AssertionError):
        return None


def messages(path, channels=None):
    """Yield Message(channel, log_utime, msg) per event (of channels, if given)."""
    for _, ts, ch, data in events(path):
        if channels is None or ch in channels:
            yield Message(ch, ts, decode(data))


def by_channel(path):
    """{channel: [decoded message, ...]} in log order (None for an undecodable one)."""
    out = collections.OrderedDict()
    for m in messages(path):
        out.setdefault(m.channel, []).append(m.msg)
    return out


# ---- flattening into rows ----

def type_name(msg):
    return type(msg).__name__


def _flat(msg, tname, prefix, out):
    """Columns of msg (a tname) into out; arrays of structs are left to the
    caller (spread over rows by flatten(), or side_tables())."""
    for f in schema()[tname]:
        v = getattr(msg, f.name)
        key = prefix + f.name
        if not f.dims:
            if f.type in schema():
                _flat(v, f.type, key + ".", out)
            else:
                out[key] = v
        elif f.type == "byte":
            continue                                   # image bytes: its size is a field
        elif f.type in schema():
            continue                                   # spread or a side table
        else:
            for i, x in enumerate(v):
                out["%s.%d" % (key, i)] = x


def flatten(msg):
    """Rows of one message: one per robot if it has n_robots arrays, else one."""
    tname = type_name(msg)
    base = collections.OrderedDict()
    _flat(msg, tname, "", base)
    spread = [f for f in schema()[tname] if f.dims and f.dims[0] == ROW_DIM]
    for f in spread:                                   # robots.0.x -> per-row columns below
        for k in [k for k in base if k == f.name or k.startswith(f.name + ".")]:
            del base[k]
    n = getattr(msg, ROW_DIM, 0) if spread else 0
    if not n:
        return [base]
    rows = []
    for i in range(n):
        row = collections.OrderedDict(base)
        for f in spread:
            v = getattr(msg, f.name)[i]
            if f.type in schema():
                _flat(v, f.type, f.name + ".", row)
            else:
                row[f.name] = v
        rows.append(row)
    return rows


def receivers(tick, rx):
    """The robot ids (ascending) a radio delivery rx of SIM_TICK tick reaches,
    in either shape: a bit per entry of tick.robots[] (sim_radio_rx_t) or the
    ids themselves (sim_radio_rx_v1_t, logs written before the bitmask)."""
    if hasattr(rx, "to_robot_id"):
        return list(rx.to_robot_id)
    return sorted(tick.robots[i].robot_id for i in range(min(tick.n_robots, 16 * rx.n_mask))
                  if (rx.to_mask[i // 16] & 0xffff) >> (i % 16) & 1)


def side_tables(msg, index):
    """{field: rows} of msg's arrays of structs not sized by n_robots, each row
    keyed by msg_index (the message's position in its channel) and utime. A
    radio delivery's receivers are n_to and to_robot_id.0, .1, ... (ids,
    ascending) whichever shape the log has (receivers())."""
    out = {}
    for f in schema()[type_name(msg)]:
        if f.dims and f.type in schema() and f.dims[0] != ROW_DIM:
            rows = []
            for el in getattr(msg, f.name):
                row = collections.OrderedDict([("msg_index", index), ("utime", msg.utime)])
                _flat(el, f.type, "", row)
                if f.type == "sim_radio_rx_t":
                    del row["n_mask"]
                    to = receivers(msg, el)
                    row["n_to"] = len(to)
                    row.update(("to_robot_id.%d" % i, x) for i, x in enumerate(to))
                rows.append(row)
            out[f.name] = rows
    return out


def unit_of(tname, column):
    """The unit of a flattened column of type tname ("" if none is stated)."""
    t, unit = tname, ""
    for part in column.split("."):
        if part.isdigit():
            continue
        f = next((f for f in schema().get(t, []) if f.name == part), None)
        if f is None:
            return ""
        t, unit = f.type, f.unit
    return unit


def rows(path, channel):
    """Every row of channel (flatten()), for pandas: pd.DataFrame(rows(log, "STATUS_R01"))."""
    out = []
    for m in messages(path, {channel}):
        if m.msg is not None:
            out.extend(flatten(m.msg))
    return out


if __name__ == "__main__":
    if sys.argv[1:] in (["--help"], ["-h"]):
        print("usage: python3 -c 'import lcmlog' (a module; tools/log/export.py is its command line)\n")
        print(__doc__)
        sys.exit(0)
    print("lcmlog: a module to import (tools/log/lcmlog.py --help); tools/log/export.py writes CSVs", file=sys.stderr)
    sys.exit(2)

#!/usr/bin/env python3
"""Write a run's log as CSV files, one per channel (make export LOG=...).

    python3 tools/log/export.py runs/<run>/bus.lcmlog [--out DIR]

Into DIR (default: the log's folder/csv):
  <CHANNEL>.csv          one row per message; SIM_TICK and the acks one row
                         per robot per message (columns robots.*, truth.*)
  <CHANNEL>.<field>.csv  the message's other arrays of structs, one row per
                         element, keyed by msg_index (the message's position
                         in <CHANNEL>.csv's messages, from 0) and utime:
                         SIM_TICK.radio.csv, SIM_TICK.objects.csv,
                         CAMERA_POSES.poses.csv (only when there are any)
  units.csv              file, column, unit: every column's unit from the
                         field comments of lcmtypes/*.lcm ("" if none)
The header names each column exactly as lcmlog.rows() does ("x_mm",
"truth.x_mm": one name per column, its unit in units.csv); flattening is
described in tools/log/lcmlog.py. Messages of no
type of ours (LCM_SELF_TEST) are counted and left out. It prints one line
per file: messages read, rows written.
Exit status: 0 done, 2 the log cannot be read or is not an LCM log, or the
generated Python types are missing (make build).
"""
import argparse
import collections
import csv
import os
import sys

import lcmlog


def write_csv(path, tname, rows):
    """One CSV of rows, its header the columns' names; returns [(column, unit)]."""
    columns = []
    seen = set()
    for r in rows:                       # union of the columns, in order of first appearance
        for k in r:
            if k not in seen:
                seen.add(k)
                columns.append(k)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in rows:
            w.writerow([r.get(c, "") for c in columns])
    return [(c, lcmlog.unit_of(tname, c)) for c in columns]


def export(log, out_dir):
    """{file name: (messages, rows)}; skipped: {channel: messages of no type of ours}."""
    tables = collections.OrderedDict()     # file -> [type name, messages, rows]
    skipped = collections.Counter()
    index = collections.Counter()
    for m in lcmlog.messages(log):
        if m.msg is None:
            skipped[m.channel] += 1
            continue
        tname = lcmlog.type_name(m.msg)
        t = tables.setdefault(m.channel + ".csv", [tname, 0, []])
        t[1] += 1
        t[2].extend(lcmlog.flatten(m.msg))
        for field, rows in lcmlog.side_tables(m.msg, index[m.channel]).items():
            elem = next(f.type for f in lcmlog.schema()[tname] if f.name == field)
            s = tables.setdefault("%s.%s.csv" % (m.channel, field), [elem, 0, []])
            s[1] += 1
            s[2].extend(rows)
        index[m.channel] += 1
    os.makedirs(out_dir, exist_ok=True)
    written = collections.OrderedDict()
    units = []
    for name, (tname, n, rows) in tables.items():
        if rows:
            units += [(name, c, u) for c, u in write_csv(os.path.join(out_dir, name), tname, rows)]
            written[name] = (n, len(rows))
    with open(os.path.join(out_dir, "units.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["file", "column", "unit"])
        w.writerows(units)
    written["units.csv"] = (0, len(units))
    return written, skipped


def main():
    ap = argparse.ArgumentParser(prog="export.py", description=__doc__.split("\n\n")[0],
                                 epilog="See the module text (head of tools/log/export.py) for the files and columns.")
    ap.add_argument("log", help="a run's bus.lcmlog")
    ap.add_argument("--out", help="output folder (default: <log folder>/csv)")
    a = ap.parse_args()
    out = a.out or os.path.join(os.path.dirname(os.path.abspath(a.log)), "csv")
    try:
        written, skipped = export(a.log, out)
    except lcmlog.LogError as e:
        print("export: %s" % e, file=sys.stderr)
        sys.exit(2)
    except OSError as e:
        print("export: %s: cannot read: %s" % (a.log, e.strerror or e), file=sys.stderr)
        sys.exit(2)
    for name, (n, r) in written.items():
        print("  %-28s %7d messages %8d rows" % (name, n, r))
    for ch, n in skipped.items():
        print("  %-28s %7d messages of no type of ours, left out" % (ch, n))
    print("export: %d files in %s" % (len(written), out))


if __name__ == "__main__":
    main()

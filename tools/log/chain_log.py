#!/usr/bin/env python3
"""chain_log: paper 003's Wi-Fi chain in a run's record (docs/mqtt.md).

    tools/log/chain_log.py RUN_DIR [--json]

Command-to-motion latency of each robot behind a relay: from the command
center's first TASK_Rnn of a task (its time in bus.lcmlog) sent while the
robot stood still, to the first SIM_ACK_Rnn whose duties are not 0 (the AVR
drives its wheels, as avr-robot acks them), both on the log's clock (the
wall clock of lcm-logger's host); then the bridge's per-topic message
counts from summary.json ("mqtt"). Exit 0, 1 if the run has no such
robot or no latency could be measured, 2 bad arguments."""
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lcmlog  # noqa: E402


def latencies(log, ids):
    """{robot id: [latency s, ...]} for each task sent to an idle robot."""
    moving = {i: False for i in ids}
    pending = {i: None for i in ids}   # the log time of a task sent while idle, until the wheels move
    seen = {i: set() for i in ids}
    out = {i: [] for i in ids}
    chans = ["TASK_R%02d" % i for i in ids] + ["SIM_ACK_R%02d" % i for i in ids]
    for m in lcmlog.messages(log, chans):
        rid = int(m.channel[-2:])
        if m.channel.startswith("TASK_R"):
            if m.msg.seq not in seen[rid]:
                seen[rid].add(m.msg.seq)
                if not moving[rid] and pending[rid] is None:
                    pending[rid] = m.log_utime
        else:
            mv = [x for x in m.msg.motors if x.duty_left_permille or x.duty_right_permille]
            moving[rid] = bool(mv)
            if mv and pending[rid] is not None:
                out[rid].append((m.log_utime - pending[rid]) * 1e-6)
                pending[rid] = None
    return out


def main():
    args = [a for a in sys.argv[1:] if a != "--json"]
    if len(args) != 1 or args[0] in ("-h", "--help"):
        print(__doc__.strip())
        sys.exit(0 if args and args[0] in ("-h", "--help") else 2)
    run_dir = args[0]
    try:
        with open(os.path.join(run_dir, "summary.json")) as f:
            s = json.load(f)
    except (OSError, ValueError) as e:
        print("chain_log: %s: %s" % (run_dir, e), file=sys.stderr)
        sys.exit(2)
    topics = (s.get("mqtt") or {}).get("topics", {})
    ids = sorted({int(k[1:3]) for k in topics})
    if not ids:
        print("chain_log: %s: no robot behind a relay (summary.json has no mqtt topics)" % run_dir, file=sys.stderr)
        sys.exit(1)
    lat = latencies(os.path.join(run_dir, "bus.lcmlog"), ids)
    every = [x for v in lat.values() for x in v]
    res = {"latency_s": {"median": statistics.median(every) if every else None, "worst": max(every) if every else None,
                         "n": len(every), "per_robot": {"R%02d" % i: v for i, v in lat.items()}},
           "topics": topics, "broker_gaps": s["mqtt"].get("broker_gaps")}
    if "--json" in sys.argv:
        print(json.dumps(res, indent=2))
    else:
        if every:
            print("command to motion through the chain: median %.1f ms, worst %.1f ms over %d commands"
                  % (1e3 * res["latency_s"]["median"], 1e3 * res["latency_s"]["worst"], len(every)))
        for i in ids:
            v = lat[i]
            print("  R%02d: %d commands, median %s ms, worst %s ms" % (
                i, len(v), "%.1f" % (1e3 * statistics.median(v)) if v else "-", "%.1f" % (1e3 * max(v)) if v else "-"))
        print("messages per topic (bad ones dropped):")
        for k in sorted(topics):
            print("  %-16s %6d  bad %d" % (k, topics[k]["messages"], topics[k]["bad"]))
    sys.exit(0 if every else 1)


if __name__ == "__main__":
    main()

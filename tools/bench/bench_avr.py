#!/usr/bin/env python3
"""bench_avr: the AVR images on the chip model, in a moving run. For each
board profile (boards/), the default square with R01 on
that board's image under simavr (build/bin/avr-robot); prints per board
R01's end error, its statuses, robot_step's worst and mean cycles, the
cycles awake per 10 ms control tick (worst, mean: the whole tick with its
interrupts) and the painted stack's high-water mark, against the tick and
the RAM. `make bench-avr` runs it; the figures are ours (simavr 1.6's
model, docs/hardware.md), not measured on a chip.

Then the image's size per controller mode (docs/modes.md: ROBOT_MODES=,
one mode per image) on the ATmega328P (uno) and the ATmega16A (sparkv)
boards: flash and static RAM against the budget make firmware checks
(the chip's less 2 KB flash and 320 B RAM), or that the link refuses it
(larger than the chip's flash).

usage: bench_avr.py [--boards generic,sparkv,uno] [--no-sizes] [--sizes-only]
"""
import argparse
import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OUT = os.path.join(ROOT, "build", "bench-avr")


def board_mcu(board):
    with open(os.path.join(ROOT, "boards", board + ".h")) as f:
        return re.search(r"(?m)^#define BOARD_MCU\s+(\S+)", f.read()).group(1)


SIZE_BOARDS = ("uno", "sparkv")
SIZE_MODES = ("", "formation", "lf", "init002")   # "": no mode (tasks and grid commands only)


def mode_sizes():
    """Per board of SIZE_BOARDS and mode of SIZE_MODES: make firmware's flash and RAM, printed; 0 or 1 (a build
    failed otherwise than by not fitting)."""
    print("\nimage size per controller mode (make firmware BOARD=<board> ROBOT_MODES=<mode>, ROBOT_ID=1, no PROFILE; "
          "budget: the chip's flash less 2048 B, RAM less 320 B)")
    print("%-8s %-10s %-10s %14s %14s  %s" % ("board", "chip", "modes", "flash (B)", "static RAM (B)", "budget"))
    bad = 0
    for b in SIZE_BOARDS:
        for m in SIZE_MODES:
            p = subprocess.run(["make", "--no-print-directory", "-C", ROOT, "firmware", "BOARD=" + b,
                                "ROBOT_MODES=" + m, "ROBOT_ID=1", "AVR_BUDGET_STRICT=0"], capture_output=True, text=True)
            img = re.search(r"(?m)^image: \S+  flash (\d+) / (\d+) B .*RAM (\d+) / (\d+) B", p.stdout)
            over = re.search(r"region .text. overflowed by (\d+) bytes", p.stdout + p.stderr)
            if img:
                f, ff, r, rr = (int(x) for x in img.groups())
                fits = f <= ff - 2048 and r <= rr - 320
                print("%-8s %-10s %-10s %7d / %-6d %7d / %-6d  %s" % (b, board_mcu(b), m or "none", f, ff - 2048, r,
                                                                    rr - 320, "within" if fits else "over"))
            elif over:
                print("%-8s %-10s %-10s %14s %14s  over: the link refuses it, %s B beyond the chip's flash"
                      % (b, board_mcu(b), m or "none", "-", "-", over.group(1)))
            else:
                print("bench_avr: make firmware BOARD=%s ROBOT_MODES=%s failed: %s" % (b, m, (p.stdout + p.stderr)[-600:]),
                      file=sys.stderr)
                bad = 1
    return bad


def main():
    boards = sorted(f[:-2] for f in os.listdir(os.path.join(ROOT, "boards"))
                    if f.endswith(".h") and f != "chips.h")
    ap = argparse.ArgumentParser(description="the AVR images in the default square: cycles per tick, stack")
    ap.add_argument("--boards", default=",".join(boards), help="comma list (default: every board profile)")
    ap.add_argument("--no-sizes", action="store_true", help="skip the image sizes per controller mode")
    ap.add_argument("--sizes-only", action="store_true", help="only the image sizes per controller mode")
    a = ap.parse_args()
    if a.sizes_only:
        return mode_sizes()
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(ROOT, "scenarios", "default.yaml")) as f:
        default = f.read()
    print("%-8s %-10s %9s %9s %22s %32s %12s" % ("board", "chip", "end (mm)", "statuses", "robot_step worst/mean",
                                                  "awake per tick worst/mean (%)", "stack (B)"))
    bad = 0
    for b in a.boards.split(","):
        if b not in boards:
            print("bench_avr: no board profile %s (boards: %s)" % (b, ", ".join(boards)), file=sys.stderr)
            return 2
        text = default.replace("name: default", "name: bench_avr_" + b).replace(
            "  - id: 1\n", "  - id: 1\n    firmware: %s\n    board: %s\n" % (board_mcu(b), b), 1)
        path = os.path.join(OUT, b + ".yaml")
        with open(path, "w") as f:
            f.write(text)
        p = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "launch", "run.py"), path, "--speed", "max",
                            "--quiet", "--no-plots", "--runs-dir", OUT], capture_output=True, text=True)
        run_dir = re.search(r"(?m)^run folder: (.*)$", p.stdout)
        if p.returncode != 0 or not run_dir:
            print("bench_avr: %s: the run failed (exit %d): %s" % (b, p.returncode, (p.stdout + p.stderr)[-600:]),
                  file=sys.stderr)
            bad = 1
            continue
        run_dir = run_dir.group(1)
        if not os.path.isabs(run_dir):
            run_dir = os.path.join(ROOT, run_dir)
        with open(os.path.join(run_dir, "summary.json")) as f:
            s = json.load(f)
        with open(os.path.join(run_dir, "stderr.txt")) as f:
            line = [l for l in f.read().splitlines() if l.startswith("R01: AVR ")][0]
        r1 = [r for r in s["robots"] if r["id"] == 1][0]
        m = re.search(r"(\d+) statuses.*stack (\d+) of (\d+) B; robot_step: worst (\d+) cycles \(([\d.]+) ms\), "
                      r"mean (\d+) .*awake per 10 ms tick: worst (\d+) cycles \(([\d.]+) % of the tick's (\d+)\), "
                      r"mean (\d+) \(([\d.]+) %\)", line)
        st, stack, room, sw, swms, sm, aw, awp, tick, am, amp = m.groups()
        print("%-8s %-10s %9.1f %9s %13s / %-6s %14s / %-6s (%s / %s) %5s / %s" % (
            b, board_mcu(b), r1["end_error_mm"], st, sw, sm, aw, am, awp, amp, stack, room))
        print("         robot_step worst %s ms; a tick is %s cycles" % (swms, tick))
    if not a.no_sizes:
        bad |= mode_sizes()
    return bad


if __name__ == "__main__":
    sys.exit(main())

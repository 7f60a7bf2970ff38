#!/usr/bin/env python3
"""stk500_target: a pretend AVR behind an Arduino boot loader (the STK500 v1
protocol optiboot speaks) on a pseudo-terminal, so `make flash` runs avrdude's
`arduino` programmer to the end without a board: it prints the pty's path,
answers avrdude, keeps the flash pages it is sent (and reads them back for
avrdude's verify), and when avrdude leaves programming mode compares them with
the .hex. Exit 0 if every byte of the .hex was written and nothing else, 1
otherwise (the first difference named), 2 bad usage.

usage: stk500_target.py HEX SIGNATURE [--timeout S] [-- COMMAND ...]
  HEX        the image avrdude is expected to write (Intel hex)
  SIGNATURE  the device signature to report, e.g. 1e950f (ATmega328P), 1e9403 (ATmega16)
  COMMAND    run it once the pty is there, {pty} replaced by its path (e.g. make flash
             ... PORT={pty}); then exit 0 only if it exits 0 too. Without: print the path.
"""
import argparse
import os
import select
import subprocess
import sys
import time
import tty

INSYNC, OK, FAILED = 0x14, 0x10, 0x11
EOP = 0x20  # Sync_CRC_EOP


def read_hex(path):
    """{byte address: value} of an Intel hex file; raises ValueError naming the line."""
    mem, base = {}, 0
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            if not line.startswith(":"):
                raise ValueError("%s:%d: not an Intel hex record" % (path, n))
            b = bytes.fromhex(line[1:])
            if len(b) < 5 or len(b) != b[0] + 5 or sum(b) & 0xFF:
                raise ValueError("%s:%d: bad length or checksum" % (path, n))
            count, addr, kind, data = b[0], (b[1] << 8) | b[2], b[3], b[4:4 + b[0]]
            if kind == 0:
                for i, v in enumerate(data):
                    mem[base + addr + i] = v
            elif kind == 1:
                break
            elif kind == 2:
                base = ((data[0] << 8) | data[1]) << 4
            elif kind == 4:
                base = ((data[0] << 8) | data[1]) << 16
    return mem


class Target:
    """The boot loader's side of STK500 v1: flash in a dict, word addresses."""

    def __init__(self, signature):
        self.sig = signature
        self.flash = {}
        self.addr = 0          # byte address (LOAD_ADDRESS gives words)
        self.done = False
        self.commands = 0

    def reply(self, body=b""):
        return bytes([INSYNC]) + body + bytes([OK])

    def handle(self, buf):
        """Consume one whole command from the front of buf; (reply, bytes used) or (None, 0) if more is needed."""
        need = {0x30: 2, 0x31: 2, 0x50: 2, 0x51: 2, 0x75: 2, 0x41: 3, 0x55: 4, 0x56: 6, 0x42: 22}
        c = buf[0]
        if c == 0x45:                       # SET_DEVICE_EXT: n, n-1 bytes, EOP
            if len(buf) < 2 or len(buf) < buf[1] + 2:
                return None, 0
            n = buf[1] + 2
        elif c in (0x64, 0x74):             # PROG_PAGE / READ_PAGE: len hi lo, memtype, [data], EOP
            if len(buf) < 4:
                return None, 0
            size = (buf[1] << 8) | buf[2]
            n = 5 + (size if c == 0x64 else 0)
            if len(buf) < n:
                return None, 0
        elif c in need:
            n = need[c]
            if len(buf) < n:
                return None, 0
        else:
            return bytes([0x15]), 1         # Resp_STK_NOSYNC: avrdude resyncs
        cmd = buf[:n]
        if cmd[-1] != EOP:
            return bytes([0x15]), n
        self.commands += 1
        if c == 0x41:                       # GET_PARAMETER: hw/sw version etc.
            return self.reply(bytes([{0x80: 2, 0x81: 4, 0x82: 4}.get(cmd[1], 3)])), n
        if c == 0x75:                       # READ_SIGN
            return self.reply(self.sig), n
        if c == 0x55:                       # LOAD_ADDRESS (words, little endian)
            self.addr = 2 * (cmd[1] | (cmd[2] << 8))
            return self.reply(), n
        if c == 0x56:                       # UNIVERSAL (SPI passthrough): 0 for reads
            return self.reply(b"\x00"), n
        if c == 0x64:                       # PROG_PAGE
            size = (cmd[1] << 8) | cmd[2]
            if chr(cmd[3]) == "F":
                for i, v in enumerate(cmd[4:4 + size]):
                    self.flash[self.addr + i] = v
            return self.reply(), n
        if c == 0x74:                       # READ_PAGE
            size = (cmd[1] << 8) | cmd[2]
            data = bytes(self.flash.get(self.addr + i, 0xFF) for i in range(size))
            return self.reply(data), n
        if c == 0x51:                       # LEAVE_PROGMODE
            self.done = True
        return self.reply(), n              # GET_SYNC, SET_DEVICE(_EXT), ENTER_PROGMODE, LEAVE


def main():
    ap = argparse.ArgumentParser(description="a pretend Arduino boot loader (STK500 v1) on a pty for make flash")
    ap.add_argument("hex")
    ap.add_argument("signature", help="3 bytes in hex, e.g. 1e950f")
    ap.add_argument("--timeout", type=float, default=60, help="give up after S seconds (default 60)")
    argv = sys.argv[1:]
    cmd = argv[argv.index("--") + 1:] if "--" in argv else []   # -- COMMAND ... ({pty}: the pty's path)
    a = ap.parse_args(argv[:argv.index("--")] if "--" in argv else argv)
    try:
        want = read_hex(a.hex)
        sig = bytes.fromhex(a.signature)
        if len(sig) != 3:
            raise ValueError("signature %s: want 3 bytes" % a.signature)
    except (OSError, ValueError) as e:
        print("stk500_target: %s" % e, file=sys.stderr)
        return 2
    master, slave = os.openpty()
    tty.setraw(slave)
    pty = os.ttyname(slave)
    proc = None
    if cmd:
        proc = subprocess.Popen([c.replace("{pty}", pty) for c in cmd], stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True)
    else:
        print(pty, flush=True)             # the PORT for avrdude
    t = Target(sig)
    buf, t0 = b"", time.monotonic()
    while not t.done and time.monotonic() - t0 < a.timeout and (proc is None or proc.poll() is None):
        r, _, _ = select.select([master], [], [], 0.2)
        if not r:
            continue
        buf += os.read(master, 4096)
        while buf:
            out, used = t.handle(buf)
            if out is None:
                break
            os.write(master, out)
            buf = buf[used:]
    time.sleep(0.3)                        # avrdude's last reads of the reply
    if proc is not None:
        try:
            out, _ = proc.communicate(timeout=max(1.0, a.timeout - (time.monotonic() - t0)))
        except subprocess.TimeoutExpired:
            proc.kill()
            out, _ = proc.communicate()
        if proc.returncode != 0:
            sys.stderr.write(out[-3000:])
            print("stk500_target: FAILED: %s exited with %s" % (" ".join(cmd), proc.returncode), file=sys.stderr)
            return 1
        for line in out.splitlines():      # what avrdude did, in its words
            if line.startswith("avrdude ") and " -U flash:w:" in line or "bytes of flash" in line:
                print("  " + line.strip())
    if not t.done:
        print("stk500_target: avrdude did not finish within %.0f s (%d commands)" % (a.timeout, t.commands),
              file=sys.stderr)
        return 1
    written = {k: v for k, v in t.flash.items() if k in want or v != 0xFF}   # page padding is 0xFF
    diff = sorted(k for k in set(want) | set(written) if want.get(k, 0xFF) != written.get(k, 0xFF))
    if diff:
        k = diff[0]
        print("stk500_target: FAILED: %d bytes differ from %s, first at 0x%04x (hex %s, written %s)"
              % (len(diff), a.hex, k, want.get(k), written.get(k)), file=sys.stderr)
        return 1
    print("stk500_target: ok: %d bytes of %s written and read back through avrdude, %d commands"
          % (len(want), a.hex, t.commands))
    return 0


if __name__ == "__main__":
    sys.exit(main())

from itest import ROOT, HERE, RUNS, check, run, scn  # noqa: F401
# Integration tests of the real robot (issue 12): the AVR image in the loop.
# R01 of the default square runs its real .hex under simavr (build/bin/avr-robot,
# started by tools/launch/run.py for `firmware: atmega16`), R02 and R03 the host build.
import os
import re
import sys

import lcmlog


def avr_variant(name, lines):
    """tests/integration/scenarios/avr_square.yaml with R01's firmware lines replaced."""
    with open(scn("avr_square")) as f:
        text = f.read()
    text = re.sub(r"(?m)^    firmware: atmega16.*\n", "".join("    %s\n" % l for l in lines), text)
    path = os.path.join(RUNS, name + ".yaml")
    with open(path, "w") as f:
        f.write(text.replace("name: avr_square", "name: " + name))
    return path


def check_avr_run(label, path, layouts=((),)):
    """Run path once per layout (extra launcher arguments); R01 on its AVR image: the verdict, R01's end
    pose within 2 cm / 2 deg, its statuses every status period with nothing missing, no bad frame;
    returns the truth hashes."""
    hashes = []
    for extra in layouts:
        rc, out, err, run_dir, s = run(path, *extra, timeout=600)
        check(rc == 0 and s is not None and s["result"] == "ok",
              "%s: exit %d, %s %s" % (label, rc, s and s["end_reason"], err.strip()[-400:] if rc else ""))
        if not s:
            return hashes
        hashes.append(s["truth_hash"])
        r1 = [r for r in s["robots"] if r["id"] == 1][0]
        check(r1["end_error_mm"] is not None and r1["end_error_mm"] <= 20 and abs(r1["end_error_deg"]) <= 2,
              "%s: R01 ends %.1f mm / %.2f deg from its commanded pose (at most 20 mm / 2 deg)"
              % (label, r1["end_error_mm"] or -1, r1["end_error_deg"] or -1))
        period_us = 100000   # avr_square.yaml: status_period_ms 100
        st = [m.msg for m in lcmlog.messages(os.path.join(run_dir, "bus.lcmlog"), ["STATUS_R01"])]
        gaps = sorted(set(b.utime - a.utime for a, b in zip(st, st[1:])))
        want = int(s["sim_time_s"] * 1e6 / period_us)
        check(len(st) >= want - 1 and gaps == [period_us] and all(m.robot_id == 1 for m in st),
              "%s: %d statuses from the AVR in %.2f s (want %d, one each %d ms: gaps seen %s us)"
              % (label, len(st), s["sim_time_s"], want, period_us // 1000, gaps[:5]))
        with open(os.path.join(run_dir, "stderr.txt")) as f:
            line = [l for l in f.read().splitlines() if l.startswith("R01: AVR ")]
        check(len(line) == 1 and " 0 bad frames, 0 frames not queued" in line[0],
              "%s: the runner's account: %s" % (label, line[0] if line else "none"))
    return hashes


def test_avr_square_atmega16():
    """The default square with R01 on its atmega16 image under simavr (R02, R03 host-built), twice (the host robots in one process, then one each): ends within 2 cm / 2 deg, a status every 100 ms, the same truth hash."""
    hashes = check_avr_run("atmega16", scn("avr_square"), layouts=((), ("--robots-per-process", "1")))
    check(len(hashes) == 2 and hashes[0] == hashes[1],
          "atmega16: the same truth hash twice, either process layout: %s" % hashes)


def test_avr_square_atmega328p():
    """The same with R01 on the ATmega328P (Uno board) image."""
    check_avr_run("atmega328p", avr_variant("avr_square_328p", ["firmware: atmega328p"]))


def test_avr_square_sparkv():
    """The same on the Spark V board profile: 7.3728 MHz, L293D direction pins, single-channel encoders signed by the commanded direction."""
    check_avr_run("sparkv", avr_variant("avr_square_sparkv", ["firmware: atmega16", "board: sparkv"]))


def test_avr_square_mega2560():
    """The same on the Arduino Mega 2560 board (boards/mega2560.h): PWM on Timer4 (OC4A/OC4B, PH3/PH4), encoders on INT4/INT5 (PE4/PE5), B channels and direction pins on port A."""
    check_avr_run("mega2560", avr_variant("avr_square_mega2560", ["board: mega2560"]))


def test_avr_square_m32dev():
    """The same on the ATmega32 board (boards/m32dev.h): 16 MHz, an L298N's two inputs per motor on port A, B channels on port C."""
    check_avr_run("m32dev", avr_variant("avr_square_m32dev", ["firmware: atmega32", "board: m32dev"]))


def test_avr_profile_built_in():
    """A scenario's robot_model is the AVR image's robot: with ticks_per_rev 360 (the default image has 1440) tools/launch/run.py builds R01's image from the scenario (make firmware PROFILE=, robot-profile's header), and R01 ends its square within 2 cm like the host robots (before: the 1440-tick image drove a third too far and the run said ok)."""
    import glob
    import time
    t0 = time.time()
    path = avr_variant("avr_square_tpr360", ["firmware: atmega16"])
    with open(path) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(text.replace("  ticks_per_rev: 1440\n", "  ticks_per_rev: 360\n"))
    check_avr_run("ticks_per_rev 360", path)
    headers = [h for h in glob.glob(os.path.join(ROOT, "build", "avr", "generic", "r1*-m*", "robot_profile.h"))
               if os.path.getmtime(h) >= t0 - 1]
    text = open(headers[0]).read() if headers else ""
    check(len(headers) == 1 and "#define ROBOT_P_TICKS_PER_REV 360\n" in text and "avr_square_tpr360.yaml" in text,
          "R01's image was built with the scenario's 360 ticks/rev: %s" % [os.path.relpath(h, ROOT) for h in headers])


def test_avr_profile_refused():
    """What an AVR image cannot be is refused before the run, by file:line: field (exit 2): RFID tags, range sensors (the AVR HAL reads neither); a robot profile file out of range is refused by make firmware PROFILE= (exit 2, file:line: field); robot_model: {profile: NAME, field: value} overrides the profile's field."""
    import subprocess
    for name, extra, want in (
            ("avr_rfid", "rfid:\n  radius_mm: 30\n  tags: [{id: 1, x_mm: 1500, y_mm: 1500}]\n",
             ": rfid: robot 1 runs its atmega16 image (robots[0].firmware), but the AVR HAL reads no RFID tag"),
            ("avr_ranges", None,
             ": robot_model.range_sensors: robot 1 runs its atmega16 image (robots[0].firmware), but the AVR HAL "
             "reads no range sensor")):
        path = avr_variant(name, ["firmware: atmega16"])
        with open(path) as f:
            text = f.read()
        if extra:
            text = text.replace("robots:\n", extra + "robots:\n")
        else:
            text = text.replace("  cruise_speed_mm_s: 120\n",
                                "  cruise_speed_mm_s: 120\n  range_sensors: [{angle_deg: 0, max_range_mm: 1000}]\n")
        with open(path, "w") as f:
            f.write(text)
        line = next(i + 1 for i, l in enumerate(text.splitlines())
                    if l.startswith("rfid:" if extra else "  range_sensors:")) + (1 if extra else 0)   # a mapping: its first key
        rc, out, err, run_dir, s = run(path, timeout=300)
        check(rc == 2 and ("%s:%d%s" % (path, line, want)) in err and run_dir is None,
              "%s: exit %d, %s" % (name, rc, err.strip().splitlines()[-1:] if err else ""))
    bad = os.path.join(RUNS, "bad_profile.yaml")
    with open(bad, "w") as f:
        f.write("# a robot profile\nwheel_radius_mm: 30\nticks_per_rev: 2\n")
    p = subprocess.run(["make", "--no-print-directory", "-C", ROOT, "firmware", "BOARD=generic", "PROFILE=" + bad],
                       capture_output=True, text=True, timeout=300)
    check(p.returncode == 2 and (bad + ":3: robot_model.ticks_per_rev: 2 is out of range [4, 65535]") in p.stderr,
          "make firmware PROFILE=bad_profile.yaml: exit %d, %s" % (p.returncode, p.stderr.strip().splitlines()[:1]))
    over = os.path.join(RUNS, "models", "over.yaml")
    os.makedirs(os.path.dirname(over), exist_ok=True)
    with open(os.path.join(RUNS, "models", "myrobot.yaml"), "w") as f:
        f.write("wheel_radius_mm: 40\nwheel_base_mm: 150\nticks_per_rev: 1000\n")
    path = avr_variant("avr_profile_over", ["firmware: atmega16"])
    with open(path) as f:
        text = f.read()
    text = re.sub(r"(?ms)^robot_model:.*?\n(?=\S)", "robot_model: {profile: myrobot, ticks_per_rev: 2000}\n", text)
    with open(path, "w") as f:
        f.write(text)
    p = subprocess.run([os.path.join(ROOT, "build", "bin", "robot-profile"), path], capture_output=True, text=True)
    check(p.returncode == 0 and "wheel radius 40 mm, wheel base 150 mm" in p.stdout and "2000 ticks/rev" in p.stdout,
          "robot_model {profile: myrobot, ticks_per_rev: 2000}: %s" % (p.stdout + p.stderr).strip())


def test_avr_grid():
    """Paper 003's grid commands on the simulated atmega16 (built with the scenario's grid and its start cell), beside a host robot: both end in their planned cells within 2 cm / 2 deg, R01's last status names its cell."""
    rc, out, err, run_dir, s = run(scn("avr_grid"), timeout=600)
    check(rc == 0 and s is not None and s["result"] == "ok",
          "avr grid: exit %d, %s %s" % (rc, s and s["end_reason"], err.strip()[-400:] if rc else ""))
    if not s:
        return
    for r in s["robots"]:
        check(r["tasks_done"] == r["tasks_total"] == 8 and r["end_error_mm"] <= 20 and abs(r["end_error_deg"]) <= 2,
              "avr grid: R%02d did %d/%d grid commands, ends %.1f mm / %.2f deg from its planned cell (at most "
              "20 mm / 2 deg)" % (r["id"], r["tasks_done"], r["tasks_total"], r["end_error_mm"], r["end_error_deg"]))
    st = [m.msg for m in lcmlog.messages(os.path.join(run_dir, "bus.lcmlog"), ["STATUS_R01"])]
    last = st[-1] if st else None
    # FFRFFLFS from cell (0, 0) facing N: (0, 2), east to (2, 2), north to (2, 3)
    check(last is not None and (last.grid_col, last.grid_row, last.grid_heading) == (2, 3, 0),
          "avr grid: the AVR's own last status says cell %s heading %s (want (2, 3), N)"
          % (last and (last.grid_col, last.grid_row), last and last.grid_heading))


def test_avr_board_mismatch():
    """A board for the other chip, or one that is not there: the scenario is refused by file:line: field before any run."""
    for name, lines, want in (
            ("avr_bad_board", ["firmware: atmega16", "board: uno"],
             ":28: robots[0].board: board uno is an atmega328p (boards/uno.h: BOARD_MCU), not atmega16 (firmware)"),
            ("avr_no_board", ["board: nosuch"], ":27: robots[0].board: 'nosuch' is not a board (boards/nosuch.h does not exist"),
            ("avr_no_chip", ["firmware: atmega8"], ":27: robots[0].firmware: 'atmega8' is not a firmware target (a chip of "
                                                 "boards/chips.h: atmega16, atmega16a, atmega32,")):
        path = avr_variant(name, lines)
        rc, out, err, run_dir, s = run(path, timeout=300)
        check(rc == 2 and (path + want) in err and run_dir is None,
              "%s: exit %d, %s" % (" + ".join(lines), rc, err.strip().splitlines()[-1:] if err else ""))


def test_avr_square_serial():
    """The cable path: R01's UART on a pty, carried by serial-bridge (--avr-serial) at 2x real time (the bridge runs on the wall clock: 0.5 s of wall time before the command center calls R01 silent): it ends within 2 cm / 2 deg, a status every 100 ms, all through the bridge."""
    rc, out, err, run_dir, s = run(scn("avr_square"), "--avr-serial", "--speed", "2", timeout=600)
    check(rc == 0 and s is not None and s["result"] == "ok",
          "serial: exit %d, %s %s" % (rc, s and s["end_reason"], err.strip()[-400:] if rc else ""))
    if not s:
        return
    r1 = [r for r in s["robots"] if r["id"] == 1][0]
    check(r1["end_error_mm"] is not None and r1["end_error_mm"] <= 20 and abs(r1["end_error_deg"]) <= 2,
          "serial: R01 ends %.1f mm / %.2f deg from its commanded pose (at most 20 mm / 2 deg)"
          % (r1["end_error_mm"] or -1, r1["end_error_deg"] or -1))
    st = [m.msg for m in lcmlog.messages(os.path.join(run_dir, "bus.lcmlog"), ["STATUS_R01"])]
    gaps = sorted(set(b.utime - a.utime for a, b in zip(st, st[1:])))
    want = int(s["sim_time_s"] * 10)
    check(len(st) >= want - 2 and gaps == [100000],
          "serial: %d statuses through the bridge in %.2f s (want %d, one each 100 ms: gaps %s us)"
          % (len(st), s["sim_time_s"], want, gaps[:5]))
    with open(os.path.join(run_dir, "stderr.txt")) as f:
        text = f.read()
    line = [l for l in text.splitlines() if l.startswith("serial-bridge: R01:")]
    check(len(line) == 1 and " 0 dropped" in line[0], "serial: the bridge's account: %s" % (line or "none"))


def test_udp_bridge():
    """serial-bridge --udp against a pretend Wi-Fi robot (udp_robot.py): its status frame in a datagram comes out on STATUS_R05, a broken one does not; TASK_R05 from the bus goes back to the robot's address, one frame a datagram, 10 ms apart at least, FORMATION_CMD too; SIGTERM: exit 0 and its account."""
    import json
    import socket
    import subprocess
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    probe.bind(("127.0.0.1", 0))
    port = probe.getsockname()[1]
    probe.close()
    url = "udpm://239.255.%d.%d:%d?ttl=0" % (os.getpid() % 250, port % 250, 7000 + port % 2000)
    bridge = subprocess.Popen([os.path.join(ROOT, "build", "bin", "serial-bridge"), "--udp", str(port),
                               "--robot", "5=127.0.0.1", "--lcm", url], stderr=subprocess.PIPE, text=True)
    try:
        p = subprocess.run([os.path.join(ROOT, "build", "venv", "bin", "python"), os.path.join(HERE, "udp_robot.py"),
                            str(port), url], capture_output=True, text=True, timeout=60)
    finally:
        bridge.terminate()
        try:
            _, err = bridge.communicate(timeout=5)
        except subprocess.TimeoutExpired:
            bridge.kill()
            _, err = bridge.communicate()
    res = json.loads(p.stdout) if p.returncode == 0 and p.stdout.strip() else {}
    check(res.get("statuses") == [[5, 1230000]],
          "the status datagram comes out on STATUS_R05 once, the broken one not: %s %s"
          % (res.get("statuses"), p.stderr.strip()[-300:]))
    back = res.get("tasks_back", [])
    gaps_ms = [1000 * (b[1] - a[1]) for a, b in zip(back, back[1:])]
    check(len(back) == 3 and all(ok for ok, _ in back) and all(g >= 9.0 for g in gaps_ms),
          "3 tasks published: %d frames back at the robot's address, byte for byte %s, gaps %s ms "
          "(10 less the clock's grain)" % (len(back), [ok for ok, _ in back], ["%.1f" % g for g in gaps_ms]))
    check(res.get("formation_back") is True, "FORMATION_CMD published: one frame on channel 4 at the robot, byte for "
          "byte: %s" % res.get("formation_back"))
    check(bridge.returncode == 0 and "R05: 1 frames to the bus, 4 to the robot, 0 dropped; 1 bad frames in all, 0 refused" in err,
          "SIGTERM: exit %d, its account: %s" % (bridge.returncode, err.strip().splitlines()[-1:]))

def wall_cc(robot_args, timeout=30):
    """cc --wall-clock on wall_cc.yaml against wall_robot.py; (cc exit, cc stderr, robot's JSON, wall s)."""
    import json
    import subprocess
    import time
    port = 7000 + os.getpid() % 2000
    url = "udpm://239.255.%d.%d:%d?ttl=0" % (os.getpid() % 250, (os.getpid() // 250) % 250, port)
    robot = subprocess.Popen([os.path.join(ROOT, "build", "venv", "bin", "python"), os.path.join(HERE, "wall_robot.py"),
                              url, "1"] + robot_args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.monotonic()
    try:
        cc = subprocess.run([os.path.join(ROOT, "build", "bin", "cc"), "--wall-clock", "--quiet", "--scenario",
                             scn("wall_cc"), "--lcm", url], capture_output=True, text=True, timeout=timeout)
    finally:
        out, err = robot.communicate(timeout=30)
    wall = time.monotonic() - t0
    return cc.returncode, cc.stderr, json.loads(out) if out.strip() else {"err": err[-300:]}, wall


def test_cc_wall_clock():
    """cc --wall-clock, no arena: a pretend real robot (wall_robot.py, its own clock 123 s ahead) is fed its 3 tasks in order, one at a time as its statuses ask, and cc ends 0 when it reports them done; a robot that falls silent fails it (exit 1) about 1 s later."""
    rc, err, robot, wall = wall_cc(["--for", "4"])
    check(rc == 0 and "every robot has done its tasks" in err and robot.get("tasks") == [0, 1, 2],
          "3 tasks: cc exit %d after %.1f s, the robot took %s (want [0, 1, 2]) from %s task messages; %s"
          % (rc, wall, robot.get("tasks"), robot.get("offers"), err.strip().splitlines()[-1:]))
    rc, err, robot, wall = wall_cc(["--for", "4", "--silent-after", "0.35"])
    check(rc == 1 and "robot R01 stopped reporting" in err,
          "silent after 0.35 s: cc exit %d, %s" % (rc, err.strip().splitlines()[:1]))


def test_avr_tools_bad_input():
    """avr-robot, serial-bridge and stk500_target refuse bad input with a message naming it and exit 2 (3 for a device that is not there)."""
    import subprocess
    bad_board = os.path.join(RUNS, "board_no_mcu.h")
    with open(os.path.join(ROOT, "boards", "sparkv.h")) as f:
        with open(bad_board, "w") as g:
            g.write("".join(l for l in f if not l.startswith("#define BOARD_MCU")))
    elf = os.path.join(ROOT, "build", "avr", "sparkv", "r1", "robot.elf")
    avr = os.path.join(ROOT, "build", "bin", "avr-robot")
    bridge = os.path.join(ROOT, "build", "bin", "serial-bridge")
    cases = [
        ([avr, "--scenario", scn("avr_square"), "--id", "1", "--board", bad_board], 2, "--elf, --board and one --id are required"),
        ([avr, "--scenario", scn("avr_square"), "--id", "1", "--elf", elf, "--board", bad_board], 2,
         "board_no_mcu.h: BOARD_MCU: missing: a line '#define BOARD_MCU atmega16'"),
        ([avr, "--scenario", scn("avr_square"), "--id", "1", "--elf", "/nonexistent.elf", "--board",
          os.path.join(ROOT, "boards", "sparkv.h")], 2, "/nonexistent.elf: cannot read the ELF image"),
        ([bridge, "--device", "/dev/nonexistent-tty", "--baud", "38400", "--id", "1"], 3,
         "--device /dev/nonexistent-tty: No such file or directory"),
        ([bridge, "--device", "/dev/null", "--baud", "12345", "--id", "1"], 2, "--baud one of 9600 19200 38400 57600 115200"),
        ([bridge, "--udp", "9000", "--device", "/dev/null"], 2, "give --device PATH --baud B --id N, or --udp PORT"),
        ([bridge, "--udp", "0", "--robot", "1=127.0.0.1"], 2, "--udp 1..65535: got '0'"),
        ([bridge, "--udp", "9000", "--robot", "1=not-an-address"], 2,
         "--robot: ID=ADDR or ID=ADDR:PORT, ID 1..255, ADDR an IPv4 address"),
        ([sys.executable, os.path.join(ROOT, "tools", "launch", "stk500_target.py"), scn("avr_square"), "1e950f"], 2,
         "avr_square.yaml:1: not an Intel hex record"),
    ]
    for argv, code, msg in cases:
        p = subprocess.run(argv, capture_output=True, text=True, timeout=30)
        check(p.returncode == code and msg in p.stderr,
              "%s %s: exit %d (want %d), '%s'" % (os.path.basename(argv[0]) if argv[0] != sys.executable else
                                                  os.path.basename(argv[1]), " ".join(argv[-2:]), p.returncode, code,
                                                  p.stderr.strip().splitlines()[0] if p.stderr.strip() else ""))


def test_board_check_bad_input():
    """A board the chip cannot support is refused before anything is built: board-check (make firmware runs it first) names file:line: BOARD_FIELD and why, exit 2; an unknown board or a chip without a default board: make firmware exits 2 naming it."""
    import subprocess
    check_bin = os.path.join(ROOT, "build", "bin", "board-check")

    def variant(base, name, edits):
        with open(os.path.join(ROOT, "boards", base + ".h")) as f:
            text = f.read()
        for old, new in edits:
            check(re.search(old, text, re.M) is not None, "board variant %s: '%s' is in boards/%s.h" % (name, old, base))
            text = re.sub(old, new, text, flags=re.M)
        path = os.path.join(RUNS, name + ".h")
        with open(path, "w") as f:
            f.write(text)
        line = next(i + 1 for i, l in enumerate(text.splitlines()) if new.split("\n")[0] in l)
        return path, line

    cases = [
        ("uno", "no_timer4", [(r"^#define BOARD_PWM_TIMER 1", "#define BOARD_PWM_TIMER 4")],
         "BOARD_PWM_TIMER: the atmega328p has no 16-bit Timer4 (its 16-bit timers: 1)"),
        ("generic", "no_oc1c", [(r"^#define BOARD_PWM_LEFT A", "#define BOARD_PWM_LEFT C")],
         "BOARD_PWM_LEFT: Timer1 of the atmega16 has no channel C (OC1C)"),
        ("uno", "no_int4", [(r"^#define BOARD_ENC_LEFT_INT 0", "#define BOARD_ENC_LEFT_INT 4")],
         "BOARD_ENC_LEFT_INT: the atmega328p has no INT4 (its external interrupts: 0, 1)"),
        ("uno", "no_port_a", [(r"^#define BOARD_MOTOR_PORT C", "#define BOARD_MOTOR_PORT A")],
         "BOARD_MOTOR_PORT: the atmega328p has no port A (its ports: BCD)"),
        ("uno", "no_pc7", [(r"^#define BOARD_FAULT_PORT B", "#define BOARD_FAULT_PORT C"),
                           (r"^#define BOARD_FAULT_BIT 5", "#define BOARD_FAULT_BIT 7")],
         "BOARD_FAULT_BIT: PC7 (the fault output) does not exist on the atmega328p (PC0..PC5; PC6 is RESET)"),
        ("generic", "pin_twice", [(r"^#define BOARD_ENC_B_LEFT_BIT 6", "#define BOARD_ENC_B_LEFT_BIT 5")],
         "BOARD_ENC_B_LEFT_BIT: PD5 (the left encoder's B) is also the left PWM (BOARD_PWM_LEFT)"),
        ("mega2560", "no_usart4", [(r"^#define BOARD_UART 0", "#define BOARD_UART 4")],
         "BOARD_UART: the atmega2560 has no USART4 (its USARTs: 0, 1, 2, 3)"),
        ("mega2560", "uart_pins", [(r"^#define BOARD_ENC_LEFT_INT 4", "#define BOARD_ENC_LEFT_INT 2"),
                                   (r"^#define BOARD_UART 0", "#define BOARD_UART 1")],
         "BOARD_UART: PD2 (the USART's RXD) is also the left encoder's A (BOARD_ENC_LEFT_INT)"),
        ("generic", "no_chip", [(r"^#define BOARD_MCU atmega16", "#define BOARD_MCU atmega8")],
         "BOARD_MCU: 'atmega8' is not a chip of boards/chips.h (atmega16, atmega16a,"),
        ("generic", "typo", [(r"^#define BOARD_PWM_TIMER 1", "#define BOARD_PWM_TIMR 1")],
         "BOARD_PWM_TIMR: not a board field"),
        ("generic", "clock", [(r"^#define BOARD_F_CPU 8000000UL", "#define BOARD_F_CPU 12000000UL")],
         "BOARD_F_CPU: 12000000 Hz gives no exact 10 ms tick on Timer0"),
        ("generic", "bit9", [(r"^#define BOARD_LEFT_FWD_BIT 0", "#define BOARD_LEFT_FWD_BIT 9")],
         "BOARD_LEFT_FWD_BIT: '9' is not a number 0..7"),
    ]
    for base, name, edits, want in cases:
        path, line = variant(base, name, edits)
        p = subprocess.run([check_bin, path], capture_output=True, text=True, timeout=30)
        check(p.returncode == 2 and ("%s:%d: %s" % (path, line, want)) in p.stderr,
              "%s: exit %d, %s" % (name, p.returncode, p.stderr.strip()))
    for args, want in ((["BOARD=nosuch"], "firmware: unknown BOARD 'nosuch' (no boards/nosuch.h); boards: generic"),
                       (["TARGET=atmega644p"], "firmware: TARGET=atmega644p has no default board (boards/chips.h): name one"),
                       (["TARGET=atmega8"], "firmware: unknown TARGET 'atmega8' (not a row of boards/chips.h)")):
        p = subprocess.run(["make", "--no-print-directory", "-C", ROOT, "firmware"] + args, capture_output=True,
                           text=True, timeout=120)
        check(p.returncode == 2 and want in p.stderr,
              "make firmware %s: exit %d, %s" % (" ".join(args), p.returncode, p.stderr.strip().splitlines()[:1]))


def scratch_copy(name):
    """A copy of the tree (the tracked files, and build/ without the venv) under RUNS/name, for tests that
    add files to it; the build in it is up to date, so make rebuilds only what the change touches."""
    import shutil
    import subprocess
    dst = os.path.join(RUNS, name)
    shutil.rmtree(dst, ignore_errors=True)
    files = subprocess.run(["git", "-C", ROOT, "ls-files", "-co", "--exclude-standard"], capture_output=True,
                           text=True, check=True).stdout.split()
    for f in files:
        if os.path.isfile(os.path.join(ROOT, f)):
            os.makedirs(os.path.dirname(os.path.join(dst, f)), exist_ok=True)
            shutil.copy2(os.path.join(ROOT, f), os.path.join(dst, f))
    shutil.copytree(os.path.join(ROOT, "build"), os.path.join(dst, "build"), symlinks=True,
                    ignore=shutil.ignore_patterns("venv", "test-runs", "fuzz", "bench-avr"))
    return dst


def test_new_board_scratch():
    """A new board is one file: in a scratch copy of the tree, make new-board NAME=scratchbot MCU=atmega1284p writes boards/scratchbot.h (the only file added), make builds it (board-check against the chip's row, the image) and the default square runs with R01 on it in the simavr loop, ending within 2 cm; a board file naming a timer its chip lacks is refused by make firmware, naming the field (exit 2)."""
    import subprocess
    dst = scratch_copy("scratch_board")
    before = set(subprocess.run(["git", "-C", ROOT, "ls-files", "-co", "--exclude-standard"], capture_output=True,
                                text=True).stdout.split())
    p = subprocess.run(["make", "--no-print-directory", "-C", dst, "new-board", "NAME=scratchbot", "MCU=atmega1284p"],
                       capture_output=True, text=True, timeout=300)
    check(p.returncode == 0 and os.path.isfile(os.path.join(dst, "boards", "scratchbot.h")) and
          "board scratchbot: atmega1284p at 16.0000 MHz" in p.stdout,
          "make new-board NAME=scratchbot MCU=atmega1284p: exit %d, %s" % (p.returncode, (p.stdout + p.stderr).strip()[-300:]))
    added = []
    for d, _, fs in os.walk(dst):
        if os.path.relpath(d, dst).split(os.sep)[0] in ("build", "runs"):
            continue
        added += [os.path.relpath(os.path.join(d, f), dst) for f in fs
                  if os.path.relpath(os.path.join(d, f), dst) not in before]
    check(added == ["boards/scratchbot.h"], "the only file the new board adds: %s" % added)
    p = subprocess.run(["make", "--no-print-directory", "-C", dst, "-j2", "build"], capture_output=True, text=True,
                       timeout=900)
    check(p.returncode == 0, "make build in the scratch copy: exit %d, %s" % (p.returncode, p.stderr.strip()[-300:]))
    p = subprocess.run(["make", "--no-print-directory", "-C", dst, "firmware", "BOARD=scratchbot"], capture_output=True,
                       text=True, timeout=900)
    last = p.stdout.strip().splitlines()[-1:] or [""]
    check(p.returncode == 0 and re.match(r"image: build/avr/scratchbot/r1/robot.hex  flash \d+ / 131072 B \([\d.]+ %\)  "
                                         r"RAM \d+ / 16384 B$", last[0]) is not None,
          "make firmware BOARD=scratchbot: exit %d, last line '%s'" % (p.returncode, last[0]))
    with open(scn("avr_square")) as f:
        text = f.read()
    text = re.sub(r"(?m)^    firmware: atmega16.*\n", "    board: scratchbot\n", text).replace("name: avr_square",
                                                                                       "name: avr_scratchbot")
    path = os.path.join(dst, "avr_scratchbot.yaml")
    with open(path, "w") as f:
        f.write(text)
    p = subprocess.run([sys.executable, os.path.join(dst, "tools", "launch", "run.py"), path, "--speed", "max", "--quiet",
                        "--no-plots", "--runs-dir", os.path.join(dst, "runs")], capture_output=True, text=True, timeout=900)
    m = re.search(r"(?m)^run folder: (.*)$", p.stdout)
    s = None
    if m:
        run_dir = m.group(1) if os.path.isabs(m.group(1)) else os.path.join(os.getcwd(), m.group(1))
        with open(os.path.join(run_dir, "summary.json")) as f:
            s = __import__("json").load(f)
    r1 = s and [r for r in s["robots"] if r["id"] == 1][0]
    check(p.returncode == 0 and s and s["result"] == "ok" and r1["end_error_mm"] <= 20 and abs(r1["end_error_deg"]) <= 2,
          "the square with R01 on scratchbot (atmega1284p) in the loop: exit %d, R01 %s mm / %s deg, %s"
          % (p.returncode, r1 and r1["end_error_mm"], r1 and r1["end_error_deg"], p.stderr.strip()[-300:]))
    # a board the chip cannot support, refused at build time naming the field
    with open(os.path.join(dst, "boards", "scratchbot.h")) as f:
        text = f.read()
    with open(os.path.join(dst, "boards", "badbot.h"), "w") as f:
        f.write(text.replace("#define BOARD_PWM_TIMER 1 ", "#define BOARD_PWM_TIMER 4 "))
    line = next(i + 1 for i, l in enumerate(text.splitlines()) if l.startswith("#define BOARD_PWM_TIMER"))
    p = subprocess.run(["make", "--no-print-directory", "-C", dst, "firmware", "BOARD=badbot"], capture_output=True,
                       text=True, timeout=300)
    check(p.returncode == 2 and ("boards/badbot.h:%d: BOARD_PWM_TIMER: the atmega1284p has no 16-bit Timer4 (its 16-bit "
                                 "timers: 1, 3)" % line) in p.stderr and "avr-gcc" not in p.stdout,
          "make firmware BOARD=badbot (Timer4 on an atmega1284p): exit %d, %s" % (p.returncode, p.stderr.strip()[-300:]))


def test_every_chip():
    """Every chip of boards/chips.h builds and runs: a board written by make new-board for each chip that has no shipped board (in a scratch copy), its image built and run by avr_sim_check under simavr (29 statuses and broadcasts, the clock within 10 ms, the stack's margin)."""
    import subprocess
    dst = scratch_copy("scratch_chips")
    chips = subprocess.run(["awk", "-v", "field=1", "-f", "mk/chips.awk", "boards/chips.h"], cwd=ROOT,
                           capture_output=True, text=True).stdout.split()
    shipped = set(subprocess.run(["awk", "-v", "field=13", "-f", "mk/chips.awk", "boards/chips.h"], cwd=ROOT,
                                 capture_output=True, text=True).stdout.split())
    boards_mcu = {}
    for f in os.listdir(os.path.join(ROOT, "boards")):
        if f.endswith(".h") and f != "chips.h":
            m = re.search(r"(?m)^#define BOARD_MCU (\S+)", open(os.path.join(ROOT, "boards", f)).read())
            boards_mcu[m.group(1)] = f[:-2]
    check(len(chips) >= 11 and shipped, "boards/chips.h lists %d chips: %s" % (len(chips), " ".join(chips)))
    sim_check = os.path.join(dst, "build", "avr", "avr_sim_check")
    # the target as the Makefile names it (relative): a fresh tree has none yet (integration runs
    # before firmware-check in make test)
    p = subprocess.run(["make", "--no-print-directory", "-C", dst, "build/avr/avr_sim_check"], capture_output=True,
                       text=True, timeout=300)
    built = p.returncode == 0 and os.access(sim_check, os.X_OK)
    check(built, "avr_sim_check builds in the scratch copy (exit %d) %s" % (p.returncode, p.stderr.strip()[-200:]))
    if not built:
        return
    for chip in chips:
        board = boards_mcu.get(chip)
        if not board:
            board = "t_" + chip
            p = subprocess.run(["make", "--no-print-directory", "-C", dst, "new-board", "NAME=" + board, "MCU=" + chip],
                               capture_output=True, text=True, timeout=300)
            check(p.returncode == 0, "%s: make new-board: exit %d, %s" % (chip, p.returncode, p.stderr.strip()[-200:]))
        p = subprocess.run(["make", "--no-print-directory", "-C", dst, "firmware", "BOARD=" + board], capture_output=True,
                           text=True, timeout=900)
        last = (p.stdout.strip().splitlines() or [""])[-1]
        check(p.returncode == 0 and last.startswith("image: build/avr/%s/r1/robot.hex" % board),
              "%s (%s): make firmware: exit %d, %s" % (chip, board, p.returncode, last or p.stderr.strip()[-200:]))
        f_cpu = re.search(r"(?m)^#define BOARD_F_CPU (\d+)", open(os.path.join(dst, "boards", board + ".h")).read()).group(1)
        p = subprocess.run([sim_check, os.path.join(dst, "build", "avr", board, "r1", "robot.elf"), chip, f_cpu, board],
                           capture_output=True, text=True, timeout=300, cwd=dst)
        out = (p.stdout + p.stderr).strip().splitlines()
        check(p.returncode == 0 and "29 status frames, 29 state broadcasts" in p.stdout,
              "%s (%s) in simavr: exit %d, %s" % (chip, board, p.returncode, out[-1][:200] if out else ""))


def test_firmware_output():
    """What a student reads: make firmware prints one line per file compiled and last the image with its flash and RAM (V=1: the compiler's commands); TARGET=esp8266 also writes a flashable robot.bin (esptool elf2image + merge_bin: a valid v1 image whose entry is the ELF's, the IROM at 0x10000); make flash with no board ends with the hint (cable, port permissions, make flash-check)."""
    import subprocess
    sparkv_main = os.path.join(ROOT, "build", "avr", "sparkv", "r7", "main_avr.o")
    if os.path.exists(sparkv_main):
        os.remove(sparkv_main)
    p = subprocess.run(["make", "--no-print-directory", "-C", ROOT, "firmware", "BOARD=sparkv", "ROBOT_ID=7"],
                       capture_output=True, text=True, timeout=600)
    lines = p.stdout.rstrip().splitlines()
    long_lines = [l for l in lines if len(l) > 120]
    check(p.returncode == 0 and "  avr-gcc  firmware/port/avr/main_avr.c (robot 7)" in lines and not long_lines and
          re.match(r"image: build/avr/sparkv/r7/robot.hex  flash \d+ / 16384 B \([\d.]+ %\)  RAM \d+ / 1024 B$",
                   lines[-1] if lines else "") is not None,
          "make firmware BOARD=sparkv ROBOT_ID=7: exit %d, %d lines over 120 characters, last '%s'"
          % (p.returncode, len(long_lines), lines[-1] if lines else ""))
    os.remove(sparkv_main)
    p = subprocess.run(["make", "--no-print-directory", "-C", ROOT, "firmware", "BOARD=sparkv", "ROBOT_ID=7", "V=1"],
                       capture_output=True, text=True, timeout=600)
    check(p.returncode == 0 and re.search(r"(?m)^avr-gcc -mmcu=atmega16a .*-c firmware/port/avr/main_avr.c", p.stdout),
          "V=1 shows the compiler's command for main_avr.c: exit %d" % p.returncode)
    p = subprocess.run(["make", "--no-print-directory", "-C", ROOT, "firmware", "TARGET=esp8266"], capture_output=True,
                       text=True, timeout=900)
    last = (p.stdout.strip().splitlines() or [""])[-1]
    binf = os.path.join(ROOT, "build", "esp8266", "robot.bin")
    check(p.returncode == 0 and last.startswith("image: build/esp8266/robot.bin  ") and os.path.isfile(binf),
          "make firmware TARGET=esp8266: exit %d, last '%s'" % (p.returncode, last))
    if os.path.isfile(binf):
        info = subprocess.run([os.path.join(ROOT, "build", "venv", "bin", "esptool.py"), "--chip", "esp8266", "image_info",
                               binf], capture_output=True, text=True, timeout=120).stdout
        elf = subprocess.run(["xtensa-lx106-elf-readelf", "-h", os.path.join(ROOT, "build", "esp8266", "robot.elf")],
                             capture_output=True, text=True).stdout
        entry = re.search(r"Entry point address:\s+0x([0-9a-f]+)", elf)
        subprocess.run(["xtensa-lx106-elf-objcopy", "-O", "binary", "-j", ".irom0.text",
                        os.path.join(ROOT, "build", "esp8266", "robot.elf"), binf + ".irom"], check=True)
        irom = open(binf + ".irom", "rb").read()
        image = open(binf, "rb").read()
        check("Checksum:" in info and "(valid)" in info and entry and ("Entry point: %s" % entry.group(1)) in info and
              image[0x10000:0x10000 + len(irom)] == irom,
              "robot.bin: %s, entry %s, the IROM (%d B) at flash 0x10000: %s"
              % (re.findall(r"Checksum: .*", info), entry and entry.group(1), len(irom),
                 image[0x10000:0x10000 + len(irom)] == irom))
    p = subprocess.run(["make", "--no-print-directory", "-C", ROOT, "flash", "BOARD=generic", "PROGRAMMER=arduino",
                        "PORT=/dev/ttyNOSUCH0", "BAUD=115200"], capture_output=True, text=True, timeout=300)
    ours = [l for l in p.stderr.strip().splitlines() if not l.startswith("make")]
    check(p.returncode != 0 and ours and ours[-1].startswith("flash: no atmega16 answered on PORT=/dev/ttyNOSUCH0") and
          "cable" in ours[-1] and "ls -l /dev/ttyNOSUCH0" in ours[-1] and "dialout" in ours[-1] and
          "make flash-check" in ours[-1],
          "make flash with no board: exit %d, last line '%s'" % (p.returncode, ours[-1] if ours else ""))


def test_spy_headless():
    """make spy on a machine without a display: tools/launch/deps.sh installs xvfb, xvfb-run runs lcm-spy, and what the user sees has every one of our types found (lcmtypes/*.lcm and the old log shapes of lcmtypes/legacy/) and no ClassDiscoverer trace (the missing commons-io jar of xmlgraphics-commons is on the class path)."""
    import signal
    import subprocess
    import time
    check(any(os.access(os.path.join(d, "xvfb-run"), os.X_OK) for d in os.environ.get("PATH", "").split(":")),
          "xvfb-run is installed (tools/launch/deps.sh: xvfb)")
    subprocess.run(["make", "--no-print-directory", "-C", ROOT, "build/ftb_types.jar"], capture_output=True, timeout=300)
    env = dict(os.environ, LCM_DEFAULT_URL="udpm://239.255.76.98:7698?ttl=0")
    p = subprocess.Popen(["xvfb-run", "-a", os.path.join(ROOT, "tools", "launch", "spy.sh"),
                          os.path.join(ROOT, "build", "ftb_types.jar")], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True, env=env, start_new_session=True)
    time.sleep(40)   # the JVM's start and its scan of the class path, on a loaded machine (its stdout comes at exit)
    os.killpg(p.pid, signal.SIGTERM)
    out = p.communicate(timeout=30)[0]
    import glob
    n_types = len(glob.glob(os.path.join(ROOT, "lcmtypes", "*.lcm")) + glob.glob(os.path.join(ROOT, "lcmtypes", "legacy", "*.lcm")))
    check(n_types >= 19 and ("Found %d LCM types" % n_types) in out and "ClassDiscoverer" not in out and "spy: watching udpm://239.255.76.98:7698" in out,
          "lcm-spy under xvfb-run: %s" % out.strip().replace("\n", " | ")[:400])


TESTS = [test_avr_square_atmega16, test_avr_square_atmega328p, test_avr_square_sparkv, test_avr_square_mega2560,
         test_avr_square_m32dev, test_avr_profile_built_in, test_avr_profile_refused, test_avr_grid, test_avr_board_mismatch,
         test_avr_square_serial, test_udp_bridge, test_cc_wall_clock, test_avr_tools_bad_input, test_board_check_bad_input,
         test_new_board_scratch, test_every_chip, test_firmware_output, test_spy_headless]

if __name__ == "__main__":
    print("usage: it_robot is a module of tests/integration/run_all.py: "
          "run_all.py avr_square_atmega16 avr_square_atmega328p avr_square_sparkv avr_square_mega2560 "
          "avr_square_m32dev avr_profile_built_in avr_profile_refused avr_board_mismatch "
          "avr_square_serial udp_bridge cc_wall_clock avr_tools_bad_input board_check_bad_input new_board_scratch "
          "every_chip firmware_output spy_headless")

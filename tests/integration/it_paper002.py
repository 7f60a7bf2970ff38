"""Paper 002 in the kinematic arena: every robot's firmware runs the
initialisation (firmware/core/robot002.h) on what it hears on the radio; the
run is read back by tools/log/log002.py (the robots' broadcasts for their events,
the truth for distances and the formation)."""
import os
import re
import subprocess
import sys

from itest import ROOT, HERE, RUNS, check, run, scn  # noqa: F401
import log002

PAPER_51 = [0.11, 3.21, 6.33, 9.46]        # S002-1: robot 3's first four potential collisions [s]
EVENT_TOL_S = 0.2                          # the bound on an event time
SEP_TOL_51_MM = 5.0                        # S002-1: a robot reacts one tick after it is within d_safe
SEP_TOL_52_MM = 15.0                       # S002-2 with the guard (docs/paper002.md)


def arena_run(path, *args):
    rc, out, err, run_dir, summary = run(path, *args)
    check(rc == 0 and run_dir is not None, "%s ran to its end (exit %d)%s" % (
        os.path.basename(path), rc, "" if rc == 0 else ": " + (out + err)[-400:]))
    return (log002.analyse(run_dir), summary) if run_dir else (None, None)


def test_paper002_wedge():
    """S002-1 (wedge of 3) in the arena: robot 3 reacts at the paper's first four instants
    within 0.2 s, moves to point C at the second, the wedge forms with no contact and the
    closest approach is at least d_safe - 5 mm; a second run has the same truth hash."""
    a, s = arena_run(os.path.join(ROOT, "scenarios", "paper002_wedge.yaml"))
    if not a:
        return
    ev = [e for e in a["events"] if e[1] == 3]
    check(len(ev) >= 4 and all(abs(e[0] - p) <= EVENT_TOL_S for e, p in zip(ev, PAPER_51)),
          "robot 3's potential collisions at %s s, the paper's %s (within %.1f s)"
          % ([round(e[0], 3) for e in ev], PAPER_51, EVENT_TOL_S))
    check(all(e[2] == 2 for e in ev), "each with robot 2 nearest: %s" % [e[2] for e in ev])
    check(any(abs(t - 3.19) <= EVENT_TOL_S and i == 3 and q == "C" for t, i, p, q in a["switches"]),
          "robot 3 leaves the singular point A for C near 3.19 s: %s" % a["switches"])
    check(a["formed_s"] is not None and a["formed_s"] < 50.0, "formed at %s s (every |e| <= %g mm)"
          % (a["formed_s"], a["settle_mm"]))
    check(a["contacts"] == 0, "contacts: %d" % a["contacts"])
    check(a["min_sep_mm"] >= a["d_safe_mm"] - SEP_TOL_51_MM, "min separation %.1f mm >= d_safe %g - %g"
          % (a["min_sep_mm"], a["d_safe_mm"], SEP_TOL_51_MM))
    rc, out, err, run_dir, s2 = run(os.path.join(ROOT, "scenarios", "paper002_wedge.yaml"))
    check(s2 is not None and s2["truth_hash"] == s["truth_hash"], "same seed, same truth hash: %s, %s"
          % (s["truth_hash"], s2 and s2["truth_hash"]))


def test_paper002_wedge_ab():
    """S002-1 with the paper's head points only (A and B, no C; paper002_wedge_ab.yaml) in the arena: robot 3's
    potential collisions at the paper's first four instants within 0.05 s, A -> B where A is singular near
    3.19 s and back to A, no switch near the paper's 9.46 s; formed with no contact."""
    a, s = arena_run(os.path.join(ROOT, "scenarios", "paper002_wedge_ab.yaml"), "--in-process")
    if not a:
        return
    ev = [e for e in a["events"] if e[1] == 3]
    check(len(ev) >= 4 and all(abs(e[0] - p) <= 0.05 for e, p in zip(ev, PAPER_51)),
          "robot 3's potential collisions at %s s, the paper's %s (within 0.05 s)"
          % ([round(e[0], 3) for e in ev], PAPER_51))
    sw = [(round(t, 3), p, q) for t, i, p, q in a["switches"] if i == 3]
    check(any(abs(t - 3.19) <= 0.05 and (p, q) == ("A", "B") for t, p, q in sw),
          "robot 3 leaves A for B near 3.19 s: %s" % sw)
    check(not any(abs(t - 9.46) <= 0.5 for t, p, q in sw), "no switch near the paper's 9.46 s: %s" % sw)
    check(a["formed_s"] is not None and a["contacts"] == 0, "formed at %s s, contacts %d"
          % (a["formed_s"], a["contacts"]))


def test_paper002_diamond():
    """S002-2 (diamond of 5) in the arena with our guard: robots 2 and 3 start at once,
    4 and 5 after the 30 s step; robot 5 reacts near robot 2 and robot 4 near robot 3 within
    0.2 s of the paper's 30.22 and 30.23 s; formed, no contact, closest approach at least
    d_safe - 15 mm. Without the guard (the paper's laws) the run also forms but comes far
    inside d_safe (docs/paper002.md): checked as recorded, below d_safe - 100 mm."""
    src = os.path.join(ROOT, "scenarios", "paper002_diamond.yaml")
    guarded = os.path.join(RUNS, "paper002_diamond_guard.yaml")
    os.makedirs(RUNS, exist_ok=True)
    with open(src) as f, open(guarded, "w") as g:
        text = f.read()
        g.write(text.replace("guard: false", "guard: true"))
    check("guard: false" in text, "the scenario names its guard (false) for the copy to turn on")
    a, _ = arena_run(guarded)
    if not a:
        return
    act = {i: t for t, i, p in a["activations"]}
    check(sorted(act) == [2, 3, 4, 5] and max(act[2], act[3]) < 0.01 and
          all(abs(act[i] - act[2] - 30.0) <= 0.01 for i in (4, 5)),
          "activations %s: {2, 3} at the start, {4, 5} 30 s later" % {i: round(t, 3) for i, t in act.items()})
    first = {}
    for t, i, j, d, pt in a["events"]:
        first.setdefault(i, (t, j))
    check(5 in first and first[5][1] == 2 and abs(first[5][0] - 30.22) <= EVENT_TOL_S,
          "robot 5 / robot 2 at %s (paper 30.22 s)" % (first.get(5),))
    check(4 in first and first[4][1] == 3 and abs(first[4][0] - 30.23) <= EVENT_TOL_S,
          "robot 4 / robot 3 at %s (paper 30.23 s)" % (first.get(4),))
    check(a["formed_s"] is not None, "formed at %s s" % a["formed_s"])
    check(a["contacts"] == 0, "contacts: %d" % a["contacts"])
    check(a["min_sep_mm"] >= a["d_safe_mm"] - SEP_TOL_52_MM, "min separation %.1f mm >= d_safe %g - %g"
          % (a["min_sep_mm"], a["d_safe_mm"], SEP_TOL_52_MM))
    b, _ = arena_run(src)
    if b:
        check(b["formed_s"] is not None and b["min_sep_mm"] < b["d_safe_mm"] - 100.0,
              "the paper's laws alone: formed at %s s, min separation %.1f mm (the miss docs/paper002.md reports)"
              % (b["formed_s"], b["min_sep_mm"]))


def test_paper002_random():
    """The seeded N-robot generator end to end: sim002 random --yaml writes N = 5 (seed 3) for the
    arena; the firmware forms it with no contact within 0.5 s of sim002's ideal unicycles on the
    same file; a bad --tick-ms is refused with exit 2 and a message naming it."""
    sim = os.path.join(ROOT, "build", "bin", "sim002")
    path = os.path.join(RUNS, "paper002_random_n5_s3.yaml")
    os.makedirs(RUNS, exist_ok=True)
    p = subprocess.run([sim, "random", "--n", "5", "--seed", "3", "--shape", "diamond", "--guard", "--quiet",
                        "--yaml", path, "--radio-ms", "10", "--duration", "40"], capture_output=True, text=True)
    check(p.returncode == 0 and os.path.exists(path), "sim002 --yaml writes %s (exit %d)" % (os.path.basename(path),
                                                                                        p.returncode))
    ideal = subprocess.run([sim, path, "--quiet"], capture_output=True, text=True).stdout
    m = re.search(r"formed at ([0-9.]+) s", ideal)
    check(m is not None, "sim002 forms the generated file: %s" % (m.group(0) if m else ideal.strip()[-200:]))
    a, _ = arena_run(path)
    if a and m:
        t = float(m.group(1))
        check(a["formed_s"] is not None and abs(a["formed_s"] - t) <= 0.5,
              "the arena forms it at %s s, sim002 at %.3f s (within 0.5 s)" % (a["formed_s"], t))
        check(a["contacts"] == 0 and len(a["activations"]) == 4, "contacts %d, %d robots activated"
              % (a["contacts"], len(a["activations"])))
    bad = subprocess.run([sim, "random", "--n", "5", "--yaml", path, "--tick-ms", "0"], capture_output=True, text=True)
    check(bad.returncode == 2 and "--tick-ms" in bad.stderr, "--tick-ms 0 refused: exit %d, %r"
          % (bad.returncode, bad.stderr.strip()))


def test_paper002_generator():
    """tools/exp/exp_002.py's generator of the N-robot cases (make exp-002, make bench-scale) writes, byte for byte
    after the first (comment) line, the scenario sim002 random --yaml writes for the same case; its CLI
    writes a loadable file and refuses a bad --n with exit 2 naming the limits."""
    sys.path.insert(0, os.path.join(ROOT, "tools", "exp"))
    import exp_002
    sim = os.path.join(ROOT, "build", "bin", "sim002")
    os.makedirs(RUNS, exist_ok=True)
    ref = os.path.join(RUNS, "generator_sim002.yaml")
    for n, seed, shape, guard, radio in ((5, 3, "diamond", True, 10), (10, 4, "wedge", False, 10),
                                         (20, 7, "diamond", False, 1), (50, 1, "diamond", True, 1),
                                         (64, 2, "wedge", True, 10)):
        subprocess.run([sim, "random", "--n", str(n), "--seed", str(seed), "--shape", shape, "--quiet", "--yaml", ref,
                        "--tick-ms", "1", "--radio-ms", str(radio), "--duration", "5"] + (["--guard"] if guard else []),
                       capture_output=True, text=True)
        want = open(ref).read().split("\n", 1)[1]
        got = exp_002.scenario_text(n, seed, shape, guard, tick_ms=1, radio_ms=radio, duration_s=5).split("\n", 1)[1]
        check(got == want, "N = %d, seed %d, %s, guard %s, radio %d ms: the same file as sim002's (%d bytes)"
              % (n, seed, shape, guard, radio, len(want)))
    out = os.path.join(RUNS, "generator_cli.yaml")
    script = os.path.join(os.path.dirname(exp_002.__file__), "exp_002.py")
    p = subprocess.run([sys.executable, script, "scenario", "--n", "8", "--seed", "5", "--out", out],
                       capture_output=True, text=True)
    chk = subprocess.run([os.path.join(ROOT, "build", "bin", "scenario-check"), out], capture_output=True, text=True)
    check(p.returncode == 0 and chk.returncode == 0, "exp_002.py scenario writes a file the loader takes (exit %d, %d) %s"
          % (p.returncode, chk.returncode, chk.stderr.strip()[-200:]))
    p = subprocess.run([sys.executable, script, "scenario", "--n", "99", "--seed", "1", "--out", out],
                       capture_output=True, text=True)
    check(p.returncode == 2 and "--n 2..64" in p.stderr, "--n 99 refused: exit %d, %s"
          % (p.returncode, p.stderr.strip()[-120:]))


TESTS = [test_paper002_wedge, test_paper002_wedge_ab, test_paper002_diamond, test_paper002_random,
         test_paper002_generator]

if __name__ == "__main__":
    print("usage: it_paper002 is a module of tests/integration/run_all.py: "
          "run_all.py test_paper002_wedge test_paper002_diamond test_paper002_random")

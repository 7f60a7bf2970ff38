"""Paper 002 in the kinematic arena: every robot's firmware runs the
initialisation (firmware/core/robot002.h) on what it hears on the radio; the
run is read back by tools/log/log002.py (the robots' broadcasts for their events,
the truth for distances and the formation)."""
import math
import os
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


def generate(out, n, seed, *args):
    """tools/exp/exp_002.py scenario: (exit code, stderr)."""
    p = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "exp", "exp_002.py"), "scenario", "--n", str(n),
                        "--seed", str(seed), "--out", out] + list(args), capture_output=True, text=True)
    return p.returncode, p.stderr


def test_paper002_random():
    """The seeded N-robot generator end to end on the arena's kinematic engine: N = 5 (seed 3, the guard, a 10 ms
    radio) forms by the truth and as heard, the 4 followers activated two a step (the second step at least
    min_step_s = 5 s after the first), no contact, the closest approach within 15 mm of d_safe (S002-2's stated
    tolerance with the guard); the same file runs to the same truth hash, another seed's file to another; a bad
    --tick-ms is refused with exit 2 and a message naming it."""
    os.makedirs(RUNS, exist_ok=True)
    path = os.path.join(RUNS, "paper002_random_n5_s3.yaml")
    rc, err = generate(path, 5, 3, "--radio-ms", "10", "--duration", "40")
    check(rc == 0 and os.path.exists(path), "exp_002.py scenario writes %s (exit %d) %s"
          % (os.path.basename(path), rc, err.strip()[-200:]))
    a, s = arena_run(path, "--in-process")
    if not a:
        return
    check(a["formed_s"] is not None and a["formed_s"] < 40.0 and a["formed_heard_s"] is not None,
          "formed by the truth at %s s, as heard at %s s (every |e| <= %g mm before the 40 s end)"
          % (a["formed_s"], a["formed_heard_s"], a["settle_mm"]))
    act = sorted(t for t, i, p in a["activations"])
    check(len(act) == 4 and act[1] - act[0] < 0.01 and act[2] - act[1] >= 5.0 and act[3] - act[2] < 0.01,
          "4 followers activated two a step: %s s" % [round(t, 3) for t in act])
    check(a["contacts"] == 0 and a["r_contacts"] == 0, "contacts %d, centres closer than r %d"
          % (a["contacts"], a["r_contacts"]))
    check(a["min_sep_mm"] >= a["d_safe_mm"] - SEP_TOL_52_MM, "min separation %.1f mm >= d_safe %g - %g"
          % (a["min_sep_mm"], a["d_safe_mm"], SEP_TOL_52_MM))
    _, s2 = arena_run(path, "--in-process")
    other = os.path.join(RUNS, "paper002_random_n5_s4.yaml")
    generate(other, 5, 4, "--radio-ms", "10", "--duration", "40")
    _, s3 = arena_run(other, "--in-process")
    check(s2 is not None and s3 is not None and s2["truth_hash"] == s["truth_hash"] != s3["truth_hash"],
          "the same file the same truth hash (%s, %s), seed 4 another (%s)"
          % (s["truth_hash"], s2 and s2["truth_hash"], s3 and s3["truth_hash"]))
    rc, err = generate(path, 5, 3, "--tick-ms", "0")
    check(rc == 2 and "--tick-ms" in err, "--tick-ms 0 refused: exit %d, %r" % (rc, err.strip()[-200:]))


# What sim002 random --yaml wrote (after its first, comment line) at its last version, before it went
# (tools/sim002.c, issue 20 part 3): sha256's first 16 hex digits and length; the generator writes the same.
SIM002_FILES = {(5, 3, "diamond", True, 10): ("69584032fb609d58", 1326),
                (10, 4, "wedge", False, 10): ("d283f5bdae68ecb9", 1956),
                (50, 1, "diamond", True, 1): ("15b9d2067c3b49ca", 6980),
                (64, 2, "wedge", True, 10): ("ff9b5171f44d95ce", 8798)}


def test_paper002_generator():
    """tools/exp/exp_002.py's generator of the N-robot cases (make exp-002, exp-002-kin, bench-scale) against its
    stated rule, on the file as the loader reads it (scenario-check --json): N robots, robot 1 (the group leader)
    at the origin heading +x with one straight task at 50 mm/s for the duration; every other start inside the box
    of half side 0.5 sqrt(N) 3 (4 r + 60 mm), out of the leader's way (not x > -2 r with |y| < 4 r), every two
    starts at least 4 r = 520 mm apart (less 0.1 mm: the file's %.1f), headings in [-pi, pi]; the slots behind
    the leader on the lattice (diamond: ((i - j) h, (i + j) h), h = 580 / sqrt 2 mm, nearest two 580 mm apart;
    wedge: two arms (-+k h, k h)); the guard, the tick and the radio period as asked; the arena holds the starts
    and the leader's path with 3 m to spare. The same seed writes the same file, another seed other starts; the
    bytes are those sim002 random --yaml wrote before it went (SIM002_FILES); the CLI refuses --n 99 (exit 2)."""
    sys.path.insert(0, os.path.join(ROOT, "tools", "exp"))
    import exp_002
    import hashlib
    import json
    os.makedirs(RUNS, exist_ok=True)
    r, sp, v = 130.0, 4 * 130.0 + 60.0, 50.0
    h = sp / math.sqrt(2.0)
    for (n, seed, shape, guard, radio), (digest, size) in sorted(SIM002_FILES.items()):
        text = exp_002.scenario_text(n, seed, shape, guard, tick_ms=1, radio_ms=radio, duration_s=5)
        body = text.split("\n", 1)[1]
        case = "N = %d, seed %d, %s, guard %s, radio %d ms" % (n, seed, shape, guard, radio)
        check((hashlib.sha256(body.encode()).hexdigest()[:16], len(body)) == (digest, size),
              "%s: the bytes sim002 wrote (sha256 %s, %d bytes)" % (case, digest, size))
        path = os.path.join(RUNS, "generator_%d_%d.yaml" % (n, seed))
        with open(path, "w") as f:
            f.write(text)
        p = subprocess.run([os.path.join(ROOT, "build", "bin", "scenario-check"), "--json", path],
                           capture_output=True, text=True)
        check(p.returncode == 0, "%s: the loader takes it (exit %d) %s" % (case, p.returncode, p.stderr.strip()[-200:]))
        if p.returncode:
            continue
        info = json.loads(p.stdout)
        rob = info["robots"]
        check([q["id"] for q in rob] == list(range(1, n + 1)), "%s: robots 1..%d" % (case, n))
        lead = rob[0]
        check((lead["x_mm"], lead["y_mm"], lead["theta_rad"], lead["tasks"]) == (0, 0, 0, 1),
              "%s: the leader at the origin heading +x with one task: %s" % (case, lead))
        check("{straight_mm: %.0f, speed_mm_s: %.0f}" % (v * 5, v) in text, "%s: its task 250 mm at 50 mm/s" % case)
        half = 0.5 * math.sqrt(n) * 3.0 * sp
        box = [q for q in rob[1:] if abs(q["x_mm"]) > half + 0.05 or abs(q["y_mm"]) > half + 0.05]
        way = [q["id"] for q in rob[1:] if q["x_mm"] > -2 * r and abs(q["y_mm"]) < 4 * r]
        gap = min(math.hypot(p1["x_mm"] - p2["x_mm"], p1["y_mm"] - p2["y_mm"])
                  for i, p1 in enumerate(rob) for p2 in rob[i + 1:])
        heads = [q["theta_rad"] for q in rob if abs(q["theta_rad"]) > math.pi + 1e-4]
        check(not box and not way and gap >= 4 * r - 0.1 and not heads,
              "%s: starts in the box of half side %.0f mm (outside: %d), none in the leader's way (%s), closest two "
              "%.1f mm >= %.0f - 0.1, headings in [-pi, pi] (outside: %d)"
              % (case, half, len(box), way, gap, 4 * r, len(heads)))
        slots = [(q["right_mm"], q["back_mm"]) for q in info["init002"]["slots"] if q["id"] != 1]
        if shape == "diamond":
            want, s_ = [], 1
            while len(want) < n - 1:
                want += [((i - (s_ - i)) * h, s_ * h) for i in range(s_ + 1)]
                s_ += 1
        else:
            want = [(side * k * h, k * h) for k in range(1, n) for side in (-1, 1)]
        want = want[:n - 1]
        err = max(math.hypot(a_[0] - b_[0], a_[1] - b_[1]) for a_, b_ in zip(slots, want))
        near = min(math.hypot(a_[0] - b_[0], a_[1] - b_[1]) for i, a_ in enumerate(slots + [(0.0, 0.0)])
                   for b_ in (slots + [(0.0, 0.0)])[i + 1:])
        check(len(slots) == n - 1 and err <= 0.01 and abs(near - sp) <= 0.01,
              "%s: %d slots on the %s lattice (largest error %.4f mm), the nearest two %.3f mm apart (%.0f)"
              % (case, len(slots), shape, err, near, sp))
        c = info["init002"]
        check((c["guard"], c["radius_mm"], c["head_mm"], info["tick_ms"]) == (guard, r, 10, 1) and
              "period_ms: %d}" % radio in text,
              "%s: guard %s, r %g, d %g mm, tick %d ms, radio every %d ms" % (case, c["guard"], c["radius_mm"],
                                                                               c["head_mm"], info["tick_ms"], radio))
        ar = info["arena"]
        xs, ys = [q["x_mm"] for q in rob], [q["y_mm"] for q in rob]
        check(ar["x_min_mm"] <= min(xs) - 2999 and ar["x_max_mm"] >= v * 5 + max(xs) + 2999 and
              ar["y_min_mm"] <= min(ys) - 2999 and ar["y_max_mm"] >= max(ys) + 2999,
              "%s: the arena %s holds the starts and the leader's 250 mm with 3 m to spare" % (case, ar))
    same = exp_002.scenario_text(20, 7, "diamond", False, tick_ms=1, radio_ms=1, duration_s=5)
    check(same == exp_002.scenario_text(20, 7, "diamond", False, tick_ms=1, radio_ms=1, duration_s=5) and
          exp_002.starts(20, 7)[1:] != exp_002.starts(20, 8)[1:],
          "seed 7 twice the same file, seed 8 other starts")
    out = os.path.join(RUNS, "generator_cli.yaml")
    rc, err = generate(out, 8, 5)
    chk = subprocess.run([os.path.join(ROOT, "build", "bin", "scenario-check"), out], capture_output=True, text=True)
    check(rc == 0 and chk.returncode == 0, "exp_002.py scenario writes a file the loader takes (exit %d, %d) %s"
          % (rc, chk.returncode, chk.stderr.strip()[-200:]))
    rc, err = generate(out, 99, 1)
    check(rc == 2 and "--n 2..64" in err, "--n 99 refused: exit %d, %s" % (rc, err.strip()[-120:]))


TESTS = [test_paper002_wedge, test_paper002_wedge_ab, test_paper002_diamond, test_paper002_random,
         test_paper002_generator]

if __name__ == "__main__":
    print("usage: it_paper002 is a module of tests/integration/run_all.py: "
          "run_all.py test_paper002_wedge test_paper002_diamond test_paper002_random")

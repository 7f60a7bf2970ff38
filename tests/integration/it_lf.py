"""Papers 001 and 004 (issue 11) in the arena: paper 001's role switching over the radio (S001-E2, and two
followers asking at once), read back from each run's log with tools/log/lf_log.py."""
from itest import ROOT, HERE, RUN, RUNS, check, run, scn  # noqa: F401

import math
import os

import lf_log

PAPER_REQUEST_S = (8.4, 26.0)   # paper 001, experiment 2
SETTLING_S = 9.0                # paper 001: settling after a switch


def scenario(name):
    return os.path.join(ROOT, "scenarios", name + ".yaml")


def refused(bad, text, old, new, message):
    """Write text with old replaced by new to bad; scenario-check must exit 2 with 'bad:line: message', line
    the first line of new."""
    import subprocess
    with open(bad, "w") as f:
        f.write(text.replace(old, new, 1))
    first = new.strip().split("\n")[-1]
    line = [i + 1 for i, l in enumerate(open(bad)) if first in l][0]
    p = subprocess.run([os.path.join(ROOT, "build", "bin", "scenario-check"), bad], capture_output=True, text=True,
                       timeout=30)
    want = "%s:%d: %s" % (bad, line, message)
    check(p.returncode == 2 and p.stderr.strip().startswith(want),
          "scenario-check of %s: exit %d, '%s'" % (os.path.basename(bad), p.returncode, p.stderr.strip()[:200]))


def test_lf_role_switch():
    """Paper 001's role switching over the arena's radio (S001-E2): R2 asks for the lead at each obstacle
    (near the paper's 8.4 s and 26 s), R1 grants within a tick and follows at the remapped bearing, R2 hands
    it back; never two leaders, every switch completed, separation settled within 9 s after each, no contact."""
    role_switch_checks(*run(scenario("paper001_e2")))


def switch_times(log):
    """A run's role-switch messages, and the times [s] of R2's requests to R1, R1's grants to R2 and R2's
    releases to R1: (all, requests, grants, releases)."""
    sw = lf_log.switches(log)
    pick = lambda kind, frm, peer: [t for t, k, f, p in sw if k == kind and f == frm and p == peer]  # noqa: E731
    return sw, pick(lf_log.REQUEST, 2, 1), pick(lf_log.GRANT, 1, 2), pick(lf_log.RELEASE, 2, 1)


def role_switch_checks(rc, out, err, run_dir, s, label="paper001_e2"):
    """test_lf_role_switch's checks of one run of paper001_e2 (either engine)."""
    check(rc == 0 and s is not None, "%s exits 0 (%d) %s" % (label, rc, err.strip()[-300:]))
    if not s:
        return
    log = os.path.join(run_dir, "bus.lcmlog")
    sw, req, grant, rel = switch_times(log)
    check(len(req) == 2 and all(abs(a - b) < 1.0 for a, b in zip(req, PAPER_REQUEST_S)),
          "R2 asked twice, at %s s (paper 8.4, 26; within 1 s)" % [round(t, 2) for t in req])
    check(len(grant) == 2 and all(0 < g - r <= 0.05 for g, r in zip(grant, req)),
          "R1 granted at %s s, within 50 ms of each request" % [round(t, 2) for t in grant])
    check(len(rel) == 2 and all(0 < r - g < 9 for r, g in zip(rel, grant)),
          "R2 released at %s s, each within 9 s of its grant" % [round(t, 2) for t in rel])
    most, none_s = lf_log.leaders(log)
    check(most == 1 and none_s <= 0.25, "at most %d leader at once; the longest time without one %.2f s "
          "(<= one 200 ms broadcast period + a tick)" % (most, none_s))
    segs = lf_log.settling(log, 1, 2, 900, lf_log.scenario_h_mm(scenario("paper001_e2")))
    worst = [x for _, _, x in segs]
    check(len(segs) == 5 and all(x is not None and x <= SETTLING_S for x in worst),
          "separation within 2 %% of 900 mm after the start and each switch after %s s (<= 9)"
          % [None if x is None else round(x, 1) for x in worst])
    v = s["validator"]
    check(v["robot_robot_contacts"] == 0 and v["robot_obstacle_contacts"] == 0,
          "no contact (robot-robot %d, robot-obstacle %d)" % (v["robot_robot_contacts"], v["robot_obstacle_contacts"]))


def test_lf_e1():
    """S001-E1 on ODE: the leader wanders among the two boxes, the follower keeps (1000 mm, 270 deg) within
    20 mm and 2 deg while it follows, borrows the lead at the box in its way and hands it back; no contact."""
    path = scenario("paper001_e1")
    rc, out, err, run_dir, s = run(path)
    check(rc == 0 and s is not None, "paper001_e1 exits 0 (%d) %s" % (rc, err.strip()[-300:]))
    if not s:
        return
    log = os.path.join(run_dir, "bus.lcmlog")
    dl, dphi, the, n = lf_log.follow_errors(log, 1, 2, 1000, 270, lf_log.scenario_h_mm(path))
    check(n > 5000 and dl < 20 and dphi < 2.0, "while following (%d ticks): mean |dl| %.1f mm < 20, |dphi| %.2f deg"
          " < 2" % (n, dl, dphi))
    kinds = [k for _, k, _, _ in lf_log.switches(log)]
    check(kinds == [lf_log.REQUEST, lf_log.GRANT, lf_log.RELEASE], "one switch, completed: %s" % kinds)
    v = s["validator"]
    check(v["robot_robot_contacts"] + v["robot_obstacle_contacts"] + v["robot_wall_contacts"] == 0,
          "no contact (%s)" % {k: v[k] for k in ("robot_robot_contacts", "robot_obstacle_contacts",
                                                 "robot_wall_contacts")})


def test_lf_two_requests():
    """Two followers ask for the lead in the same tick (paper001_two_requests): the lower id is granted, the
    other hears it and asks again at its next obstacle and is granted after the first release; no deadlock,
    never two leaders, no contact."""
    rc, out, err, run_dir, s = run(scenario("paper001_two_requests"))
    check(rc == 0 and s is not None, "paper001_two_requests exits 0 (%d) %s" % (rc, err.strip()[-300:]))
    if not s:
        return
    log = os.path.join(run_dir, "bus.lcmlog")
    sw = lf_log.switches(log)
    req = [(t, f) for t, k, f, p in sw if k == lf_log.REQUEST]
    grants = [(t, p) for t, k, f, p in sw if k == lf_log.GRANT]
    rels = [(t, f) for t, k, f, p in sw if k == lf_log.RELEASE]
    first2 = min(t for t, f in req if f == 2)
    first3 = min(t for t, f in req if f == 3)
    check(abs(first2 - first3) < 0.005, "R2 and R3 asked in the same tick (%.2f s, %.2f s)" % (first2, first3))
    check(grants and grants[0][1] == 2 and grants[0][0] - first2 <= 0.05,
          "the first grant went to R2, the lower id, at %s s" % (grants[0][0] if grants else None))
    check([p for _, p in grants] == [2, 3] and [f for _, f in rels] == [2, 3],
          "grants to %s, releases by %s: R3 led after R2 had released (%s)"
          % ([p for _, p in grants], [f for _, f in rels], [(round(t, 2), k, f) for t, k, f, _ in sw]))
    check(all(rt > gt for (gt, _), (rt, _) in zip(grants, rels)) and len(rels) == len(grants),
          "every grant was released (%d grants, %d releases)" % (len(grants), len(rels)))
    most, none_s = lf_log.leaders(log)
    check(most == 1, "at most %d leader at once" % most)
    v = s["validator"]
    check(v["robot_robot_contacts"] == 0 and v["robot_obstacle_contacts"] == 0,
          "no contact (robot-robot %d, robot-obstacle %d), min separation %.0f mm"
          % (v["robot_robot_contacts"], v["robot_obstacle_contacts"], v["min_separation_mm"]))


def s2_centralized(folder):
    """build/test-runs/<folder> (the robot models linked in it), paper004_s2.yaml's text and the path of its
    copy there with mode: centralized."""
    copies = os.path.join(RUNS, folder)
    os.makedirs(copies, exist_ok=True)
    if not os.path.exists(os.path.join(copies, "models")):
        os.symlink(os.path.join(ROOT, "scenarios", "models"), os.path.join(copies, "models"))
    text = open(scenario("paper004_s2")).read()
    cen = os.path.join(copies, "paper004_s2_centralized.yaml")
    with open(cen, "w") as f:
        f.write(text.replace("  predict: true\n", "  predict: true\n  mode: centralized\n"))
    return copies, text, cen


def test_lf_centralized():
    """S004-2 on ODE in the centralized mode: robot 1 computes both followers' commands (l-psi, l-l) from their
    heard states and sends them; the check values are reached within 1 %; a bad mode is refused by
    file:line:field."""
    from exp_004 import CHECK, arena_final
    copies, text, cen = s2_centralized("lf_central")
    rc, out, err, run_dir, s = run(cen)
    check(rc == 0 and s is not None, "S004-2 centralized exits 0 (%d) %s" % (rc, err.strip()[-300:]))
    if not s:
        return
    log = os.path.join(run_dir, "bus.lcmlog")
    sent = {}
    for _, m in lf_log.radio(log):
        if m.kind == 5:   # radio_msg_t.KIND_COMMAND
            sent[(m.from_id, m.peer_id)] = sent.get((m.from_id, m.peer_id), 0) + 1
    check(sent.get((1, 2), 0) > 900 and sent.get((1, 3), 0) > 900 and len(sent) == 2,
          "robot 1 sent the commands, every other tick to each follower over 20 s: %s" % sent)
    r = arena_final(log)
    far = {k: round(r[k], 2) for k, want in CHECK.items() if abs(r[k] - want) > 0.01 * want}
    check(not far, "final L_12 %.1f, psi_12 %.2f deg, L_13 %.1f, L_23 %.1f mm within 1 %% of 1000, 135, 1000, 1200"
          " (outside: %s)" % (r["L12_mm"], r["psi12_deg"], r["L13_mm"], r["L23_mm"], far or "none"))
    refused(os.path.join(copies, "paper004_s2_badmode.yaml"), text, "  predict: true\n",
            "  predict: true\n  mode: central\n", "leader_follower.mode: mode 'central' is not distributed or centralized")


def test_lf_wedge():
    """S004-1 on ODE (paper004_s1, distributed, seed 1): the wedge forms, collapses to a column at the box and
    re-forms after it; the followers' wedge errors small at the end; no contact."""
    from exp_004 import arena_s1_run
    copies = os.path.join(RUNS, "lf_wedge")
    os.makedirs(copies, exist_ok=True)
    r = arena_s1_run(scenario("paper004_s1"), copies, 1)
    check(len(r["col"]) == 1 and 20 < r["col"][0] < 28 and len(r["wed"]) == 1 and r["col"][0] < r["wed"][0] < 50,
          "one column at %s s (box met near 24 s), the wedge again at %s s" % (r["col"], r["wed"]))
    wedge = [r["err"][(k, 1)] for k in range(1, 5)]
    check(all(e[2] > 0 and e[0] / e[2] < 100 and e[1] / e[2] < 0.07 for e in wedge),
          "steady wedge: |L^d - L| %s mm, |psi^d - psi| %s deg (< 100 mm, 4 deg)"
          % ([round(e[0] / max(e[2], 1)) for e in wedge], [round(e[1] / max(e[2], 1) * 57.3, 1) for e in wedge]))
    check(r["collisions"] == 0, "no contact (%d), min separation %.0f mm" % (r["collisions"], r["min_sep"]))


def test_lf_table_theta():
    """Table 1's theta_e, re-derived so one definition serves every row: on a collateral row (S001-T6,
    1000 mm at 135 deg, in-process), before its role switch, the paper's theta_L - theta_F is geometric (over
    15 deg for a follower that keeps its slot) while the re-derived one (the reference point's direction of
    motion less the front point's) stays within 5 deg; the follower keeps l within 30 mm."""
    path = scenario("paper001_t6")
    rc, out, err, run_dir, s = run(path, "--in-process")
    check(rc == 0 and s is not None, "paper001_t6 in-process exits 0 (%d) %s" % (rc, err.strip()[-300:]))
    if not s:
        return
    log = os.path.join(run_dir, "bus.lcmlog")
    h = lf_log.scenario_h_mm(path)
    check(h == 114.0, "T6's h_mm is 114 (the robot's geometry): %s" % h)
    b = lf_log.table_errors(log, 1, 2, 1000, 135, h, 30.0)["before"]
    check(b["n"] > 3000 and b["dl"] < 30 and b["dphi"] < 2.0, "T6 over 30 s to the grant (%d ticks): mean |dl| %.1f"
          " mm < 30, |dphi| %.2f deg < 2" % (b["n"], b["dl"], b["dphi"]))
    check(b["thlf"] > 15.0, "theta_L - theta_F on the 2.3 m circle at 135 deg is geometric: %.1f deg > 15" % b["thlf"])
    check(b["n_theta"] > 150 and b["theta"] < 5.0, "re-derived theta_e (%d samples of 0.2 s): %.2f deg < 5"
          % (b["n_theta"], b["theta"]))


TABLE_REQUEST_S = (70.0, 76.0)   # T1's box is at the follower's reference at 75 s; seen ~800 mm before


def test_lf_table_switch():
    """Table 1 under the paper's conditions ("before and after switching of roles"), row T1 (900 mm, 270 deg,
    in-process): its box sits where exp_001.table_box() puts it (a moved copy is refused, exit 2); R2 asks for
    the lead once, at 70-76 s, R1 grants within 50 ms, R2 hands it back within 10 s; the errors over 30 s to the
    grant and from it to 120 s (R1 following at eq 4's 90 deg while switched) within stated bounds; no contact."""
    import exp_001
    path = scenario("paper001_t1")
    exp_001.check_box(path, 900, 270)
    moved = os.path.join(RUNS, "lf_table_switch_moved.yaml")
    os.makedirs(RUNS, exist_ok=True)
    with open(moved, "w") as f:
        f.write(open(path).read().replace("box: {x_mm: -3007,", "box: {x_mm: -2907,"))
    try:
        exp_001.check_box(moved, 900, 270)
        code = 0
    except SystemExit as e:
        code = e.code
    check(code == 2, "a box 100 mm off the rule's place is refused: exit %s" % code)
    rc, out, err, run_dir, s = run(path, "--in-process")
    check(rc == 0 and s is not None, "paper001_t1 in-process exits 0 (%d) %s" % (rc, err.strip()[-300:]))
    if not s:
        return
    log = os.path.join(run_dir, "bus.lcmlog")
    sw, req, grant, rel = switch_times(log)
    check(len(sw) == 3 and len(req) == 1 and TABLE_REQUEST_S[0] <= req[0] <= TABLE_REQUEST_S[1],
          "R2 asked once, at %s s (in %s s); %d switch messages in all" % ([round(t, 2) for t in req],
                                                                          TABLE_REQUEST_S, len(sw)))
    check(len(grant) == 1 and req and 0 < grant[0] - req[0] <= 0.05,
          "R1 granted at %s s, within 50 ms of the request" % [round(t, 2) for t in grant])
    check(len(rel) == 1 and grant and 2.0 < rel[0] - grant[0] < 10.0,
          "R2 released at %s s, 2-10 s after the grant (T_clear 2 s)" % [round(t, 2) for t in rel])
    e = lf_log.table_errors(log, 1, 2, 900, 270, lf_log.scenario_h_mm(path), 30.0)
    b, a = e["before"], e["after"]
    check(b["n"] > 4000 and b["dl"] < 10 and b["dphi"] < 1.0 and b["theta"] < 1.0,
          "before the grant (%d ticks): |dl| %.1f mm < 10, |dphi| %.2f deg < 1, theta_e %.2f deg < 1"
          % (b["n"], b["dl"], b["dphi"], b["theta"]))
    check(a["n"] > 4000 and a["dl"] < 25 and a["dphi"] < 3.0 and a["theta"] < 8.0,
          "after the grant (%d ticks): |dl| %.1f mm < 25, |dphi| %.2f deg < 3, theta_e %.2f deg < 8"
          % (a["n"], a["dl"], a["dphi"], a["theta"]))
    check(a["dl"] > b["dl"], "the switch costs separation: |dl| after %.1f mm > before %.1f mm" % (a["dl"], b["dl"]))
    v = s["validator"]
    c = (v["robot_robot_contacts"], v["robot_obstacle_contacts"], v["robot_wall_contacts"])
    check(c == (0, 0, 0), "no contact (robot-robot, robot-obstacle, robot-wall: %s)" % (c,))


def test_lf_kinematic():
    """Papers 001/004 on the arena's kinematic engine in one process (run.py --kinematic, make exp-001/004 KIN=1;
    sim-lf's place): S001-E2's switches as on ODE; S001-T1 within the paper's mean bars (%l < 2.81, %phi < 0.82),
    same seed same truth hash, another seed another; S004-2's check values within 1 % in both modes; S004-1's
    column and wedge; a scenario with pushable objects refused by file and field (exit 2)."""
    from exp_004 import CHECK, arena_final, arena_s1_run
    kin = ("--in-process", "--kinematic")
    role_switch_checks(*run(scenario("paper001_e2"), *kin), label="paper001_e2 --kinematic")
    t1 = [run(scenario("paper001_t1"), *kin, "--seed", sd) for sd in ("1", "1", "2")]
    if all(r[4] for r in t1):
        h = [r[4]["truth_hash"] for r in t1]
        check(h[0] == h[1] and h[1] != h[2], "T1: same seed same truth hash, another seed another: %s" % h)
        dl, dphi, _, n = lf_log.follow_errors(os.path.join(t1[0][3], "bus.lcmlog"), 1, 2, 900, 270,
                                              lf_log.scenario_h_mm(scenario("paper001_t1")), 30.0)
        check(n > 8000 and 100 * dl / 900 < 2.81 and 100 * dphi / 270 < 0.82,
              "T1 over 30-120 s (%d ticks): %%l %.2f < 2.81, %%phi %.2f < 0.82" % (n, 100 * dl / 900, 100 * dphi / 270))
    else:
        check(False, "T1 --kinematic ran three times (%s)" % [r[0] for r in t1])
    copies, _, cen = s2_centralized("lf_kinematic")
    for mode, path in (("distributed", scenario("paper004_s2")), ("centralized", cen)):
        rc, out, err, run_dir, s = run(path, *kin)
        r = arena_final(os.path.join(run_dir, "bus.lcmlog")) if s else {}
        far = {k: round(r.get(k, 0), 2) for k, want in CHECK.items() if abs(r.get(k, 0) - want) > 0.01 * want}
        check(rc == 0 and r and not far, "S004-2 %s: L_12 %s, psi_12 %s, L_13 %s, L_23 %s within 1 %% of 1000, 135, "
              "1000, 1200 (outside: %s)" % (mode, *[round(r.get(k, 0), 1) for k in CHECK], far or "none"))
    import runlib
    runlib.KINEMATIC = True
    try:
        w = arena_s1_run(scenario("paper004_s1"), copies, 1)
    finally:
        runlib.KINEMATIC = False
    check(len(w["col"]) == 1 and 20 < w["col"][0] < 28 and len(w["wed"]) == 1 and w["col"][0] < w["wed"][0] < 50,
          "S004-1: one column at %s s, the wedge again at %s s (contacts of the engine's body discs: %d)"
          % (w["col"], w["wed"], w["collisions"]))
    import subprocess
    p = subprocess.run(RUN + [scn("push"), "--kinematic", "--in-process", "--quiet", "--runs-dir", copies],
                       capture_output=True, text=True, timeout=60)
    check(p.returncode == 2 and "push.yaml as run (--kinematic):" in p.stderr and "objects: needs the ODE engine" in
          p.stderr, "pushable objects --kinematic: exit 2 naming the file and field (%d: %s)"
          % (p.returncode, p.stderr.strip()[-200:]))


AVR_DURATION_S = 20   # test_lf_avr: each run short (the experiment's are 60 s)
AVR_DL_MM, AVR_DPHI_DEG = 25.0, 1.5   # test_lf_avr: an AVR follower's wedge errors within this of its twin's


def test_lf_avr():
    """S004-1's followers on their ATmega328P images (scenarios/paper004_avr.yaml: robots 2-5 board uno, modes [lf],
    under simavr in lockstep; no box and no sonars, the AVR HAL reads none), seed 1, 20 s, in both modes, each
    beside the same scenario all host-built: every follower moves over 4 m, its image sends a status and a
    broadcast every 100 ms (>= 195 each), no bad frame, none lost to a full queue; its mean |L^d - L| in the wedge
    from 10 s on within 25 mm and |psi^d - psi| within 1.5 deg of its host-built twin's; 0 contacts in both; each
    image's worst robot_step in cycles, under the 160000 of a 10 ms tick. A follower's image without lf, and a
    fifth follower beyond the image's tables, are refused naming the robot / the field (exit 2)."""
    import exp_004
    copies = os.path.join(RUNS, "lf_avr")
    os.makedirs(copies, exist_ok=True)
    text = open(exp_004.AVR_SCENARIO).read()
    host_text, n = exp_004.avr_twin(text)
    check(n == 4, "four AVR followers made host-built for the twin runs (%d)" % n)
    for (mode, avr_text), (_, twin_text) in zip(exp_004.avr_mode_texts(text), exp_004.avr_mode_texts(host_text)):
        got = {}
        for label, body in (("all host-built", twin_text), ("followers on the AVR", avr_text)):
            path = os.path.join(copies, "paper004_avr_%s_%s.yaml" % (mode, "host" if "host" in label else "avr"))
            with open(path, "w") as f:
                f.write(body)
            got[label] = exp_004.arena_s1_run(path, copies, 1, args=("--duration", str(AVR_DURATION_S)),
                                              in_process=False)
        h, a = got["all host-built"], got["followers on the AVR"]
        for label, r in got.items():
            check(r["collisions"] == 0, "%s, %s: 0 contacts (%d), min separation %.0f mm"
                  % (mode, label, r["collisions"], r["min_sep"]))
        st = exp_004.avr_lines(open(os.path.join(a["run"], "stderr.txt")).read())
        hm, am = exp_004.wedge_means(h), exp_004.wedge_means(a)
        first, last = a["ticks"][0][2], a["ticks"][-1][2]
        for k, rid in enumerate(exp_004.AVR_FOLLOWERS, 1):
            moved = math.hypot(last[rid].x_mm - first[rid].x_mm, last[rid].y_mm - first[rid].y_mm)
            s_ = st.get(rid, (0, 0, -1, -1, 0, 0.0))
            check(moved > 4000 and s_[0] >= 195 and s_[1] >= 195 and s_[2] == 0 and s_[3] == 0 and 0 < s_[4] < 160000,
                  "%s: R%02d on its image moved %.0f mm (> 4000), %d statuses, %d broadcasts (>= 195 each), %d bad "
                  "frames, %d not queued; robot_step worst %d cycles (%.2f ms of the 10 ms tick)"
                  % ((mode, rid, moved) + s_))
            check(am[k][2] > 500 and abs(am[k][0] - hm[k][0]) <= AVR_DL_MM and abs(am[k][1] - hm[k][1]) <= AVR_DPHI_DEG,
                  "%s: follower %d (R%02d) on the AVR keeps its wedge slot: mean |L^d - L| %.1f mm (host-built %.1f, "
                  "within %.0f), |psi^d - psi| %.2f deg (%.2f, within %.1f), %d samples from 10 s on"
                  % (mode, k, rid, am[k][0], hm[k][0], AVR_DL_MM, am[k][1], hm[k][1], AVR_DPHI_DEG, am[k][2]))
    refused(os.path.join(copies, "paper004_avr_no_lf.yaml"), text, "  - {id: 3, board: uno, modes: [lf],",
            "  - {id: 3, board: uno, modes: [formation],",
            "robots[2].modes: robot 3: its atmega328p image is not built with mode lf, which leader_follower asks "
            "of it (its modes: formation); add lf to robots[2].modes")
    import subprocess
    five = os.path.join(copies, "paper004_avr_five.yaml")
    with open(five, "w") as f:
        f.write(text.replace("  - {id: 5, board: uno, modes: [lf], start: {x_mm: -1800, y_mm: -1000, theta_deg: 0}}\n",
                             "  - {id: 5, board: uno, modes: [lf], start: {x_mm: -1800, y_mm: -1000, theta_deg: 0}}\n"
                             "  - {id: 6, start: {x_mm: -2400, y_mm: 2000, theta_deg: 0}}\n").replace(
            "{id: 5, law: lpsi}]", "{id: 5, law: lpsi}, {id: 6, law: lpsi}]"))
    line = [i + 1 for i, l in enumerate(open(five)) if l.startswith("  leader: 1")][0]   # the section's mapping
    p = subprocess.run([os.path.join(ROOT, "build", "bin", "scenario-check"), five], capture_output=True, text=True,
                       timeout=30)
    check(p.returncode == 2 and p.stderr.startswith(
        "%s:%d: leader_follower: robot 2 runs its atmega328p image (robots[1].firmware), but its image's "
        "leader-follower tables hold 4 followers and 4 waypoints (mk/avr.mk, AVR_MODE_D_lf)" % (five, line)),
        "five followers, one beyond the AVR image's tables: exit %d, '%s'" % (p.returncode, p.stderr.strip()[:240]))


TESTS = [test_lf_table_theta, test_lf_table_switch, test_lf_role_switch, test_lf_e1, test_lf_two_requests, test_lf_centralized, test_lf_wedge,
         test_lf_kinematic, test_lf_avr]

if __name__ == "__main__":
    print("usage: it_lf is a module of tests/integration/run_all.py: run_all.py " +
          " ".join(t.__name__ for t in TESTS))

#!/usr/bin/env python3
"""report: every paper's experiment in one run, and one self-contained report of them.

    build/venv/bin/python tools/exp/report.py [--quick] [--papers 000,001,002,003,004] [--jobs J] [--out DIR]
    make report [QUICK=1]

Runs each paper's experiment (tools/exp/exp_<paper>.py, as its make exp-<paper>
target does; --quick: fewer seeds, the same tables) with its run folder inside
runs/report-<time>/<paper>/ and its console output in <paper>/console.txt,
J experiments at once (default 2: the machine's two cores; the report's
order stays the papers'), then writes runs/report-<time>/index.html (figures embedded, one file to
open or send) and runs/report-<time>/index.markdown beside it (figures referenced
as files under the folder). Per paper: its table(s) with the columns paper / ours / conditions /
deviations / verdict (from the experiment's results.json, tools/exp/results.py),
or, for an experiment that writes none yet, the bars it states (missed / held)
and its console output; its figures; the truth hash of every run it made (from
each run's summary.json); its wall time and exit status. The head names the
commit (and whether the tree had changes), the machine's cores and the total
wall time.

Exit 0 when every experiment ran (a missed bar is a result, shown in the
report, not an error); 1 when an experiment crashed or left no run folder;
2 on bad arguments.
"""
import argparse
import base64
import concurrent.futures
import datetime
import glob
import html
import json
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXP = os.path.join(ROOT, "tools", "exp")
VENV_PY = os.path.join(ROOT, "build", "venv", "bin", "python")
PY = VENV_PY if os.access(VENV_PY, os.X_OK) else sys.executable   # the experiments plot with the venv's matplotlib

# paper: (title, argv for the full run, argv for --quick, whether --out DIR is taken)
EXPERIMENTS = {
    "000": ("Cen & Zhou: formations that track a target with RFID tags (S000-1)",
            ["exp_000.py", "arena"], ["exp_000.py", "arena", "--seeds", "2", "--side-seeds", "1"], False),
    "001": ("Kuppan Chetty, Singaperumal & Nagarajan: leader-follower with role switching (Table 1, S001-E1/E2)",
            ["exp_001.py"], ["exp_001.py", "--quick"], True),
    "002": ("VHRT and 3PLL: collision-free initialisation (S002-1 wedge, S002-2 diamond)",
            ["exp_002.py", "--arena"], ["exp_002.py", "--arena", "--n", "5", "--seeds", "1", "--seeds-large", "1"],
            False),
    "003": ("Grid path tracing and the Drill (S003-1)",
            ["exp_003.py"], ["exp_003.py", "--seeds", "1-2"], True),
    "004": ("Leader-follower wedge and column, l-psi and l-l (S004-1, S004-2)",
            ["exp_004.py"], ["exp_004.py", "--seeds", "1"], True),
}
COLUMNS = ("quantity", "paper", "ours", "conditions", "deviations", "verdict")
# wall time of each QUICK=1 experiment measured here [s] (load ~15 on 2 cores): the longest start first
EXPECTED_S = {"000": 84, "001": 84, "002": 85, "003": 71, "004": 26}


def git(*args):
    p = subprocess.run(["git", "-C", ROOT] + list(args), capture_output=True, text=True)
    return p.stdout.strip() if p.returncode == 0 else None


def run_experiment(paper, quick, out):
    """Run one experiment; returns a dict with its folder, exit code, wall time, console text."""
    title, full, short, takes_out = EXPERIMENTS[paper]
    argv = list(short if quick else full)
    folder = os.path.join(out, paper)
    os.makedirs(folder, exist_ok=True)
    if takes_out:
        argv += ["--out", folder]
    cmd = [PY, os.path.join(EXP, argv[0])] + argv[1:]
    print("report: paper %s: started: %s" % (paper, " ".join([os.path.relpath(cmd[1], ROOT)] + cmd[2:])), flush=True)
    t0 = time.monotonic()
    lines = []
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=ROOT)
    for line in p.stdout:
        lines.append(line)
        if line.startswith(("run folder:", "every bar", "bars missed")):
            print("  paper %s: %s" % (paper, line.rstrip()), flush=True)
    rc = p.wait()
    wall = time.monotonic() - t0
    console = "".join(lines)
    with open(os.path.join(folder, "console.txt"), "w") as f:
        f.write(console)
    run_folder = folder
    m = re.findall(r"^run folder: (.*)$", console, re.M)
    if m and not takes_out:
        run_folder = m[-1] if os.path.isabs(m[-1]) else os.path.join(ROOT, m[-1])
    crashed = rc not in (0, 1) or "\nTraceback (most recent call last):" in "\n" + console or \
        not os.path.isdir(run_folder)
    print("  paper %s: exit %d%s, %.0f s" % (paper, rc, " (CRASHED)" if crashed else "", wall), flush=True)
    return {"crashed": crashed, "paper": paper, "title": title, "cmd": cmd, "rc": rc, "wall_s": wall, "console": console,
            "folder": folder, "run_folder": run_folder if os.path.isdir(run_folder) else None}


def collect(e):
    """results.json (or the bars from the console), figures and truth hashes of one experiment's run."""
    rf = e["run_folder"]
    res = None
    if rf and os.path.exists(os.path.join(rf, "results.json")):
        with open(os.path.join(rf, "results.json")) as f:
            res = json.load(f)
    if res is None:
        missed = re.findall(r"^  MISSED (.*)$", e["console"], re.M)
        held = re.findall(r"^(every bar for paper .* held)$", e["console"], re.M)
        rows = [dict(quantity=m, paper=None, ours=None, conditions="", deviations="", verdict="missed") for m in missed]
        rows += [dict(quantity=h, paper=None, ours=None, conditions="", deviations="", verdict="held") for h in held]
        if not rows:
            rows = [dict(quantity="the experiment's bars", paper=None, ours=None, conditions="", deviations="",
                         verdict="exit %d, no bar line printed" % e["rc"])]
        res = {"paper": e["paper"], "title": e["title"], "figures": [], "truth_hashes": [],
               "notes": ["This experiment writes no results.json yet: the table holds the bars it states; its "
                         "comparison with the paper, line by line, is in its console output below."],
               "tables": [{"title": "the experiment's own bars", "conditions": "as printed in the console output",
                           "rows": rows}]}
        res["console_shown"] = True
    figs, named = [], {f["file"] for f in res.get("figures", [])}
    for f in res.get("figures", []):
        path = os.path.join(rf, f["file"])
        if os.path.exists(path):
            figs.append((path, f["caption"]))
    if rf:
        for path in sorted(glob.glob(os.path.join(rf, "*.png"))):
            if os.path.basename(path) not in named:
                figs.append((path, os.path.basename(path)))
    hashes = {h["run"]: h["truth_hash"] for h in res.get("truth_hashes", [])}
    runs = []
    if rf:
        for s in sorted(glob.glob(os.path.join(rf, "**", "summary.json"), recursive=True)):
            try:
                with open(s) as f:
                    h = json.load(f).get("truth_hash")
            except (OSError, ValueError):
                continue
            runs.append((os.path.relpath(os.path.dirname(s), rf), h))
    return res, figs, hashes, runs


def cell(v):
    if v is None:
        return "-"
    if isinstance(v, float):
        return "%g" % v
    return str(v)


def md_cell(v):
    return cell(v).replace("|", "\\|").replace("\n", " ")


def write_report(out, exps, quick, total_s):
    commit = git("rev-parse", "HEAD") or "unknown"
    dirty = git("status", "--porcelain", "--untracked-files=no")
    head = ("commit %s%s; %s; %d cores; total wall time %.0f s (%.1f min); written %s"
            % (commit, " (with uncommitted changes)" if dirty else "", "QUICK=1 (fewer seeds)" if quick else "full",
               os.cpu_count() or 0, total_s, total_s / 60.0,
               datetime.datetime.now().strftime("%Y-%m-%d %H:%M:%S")))
    h = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>Papers against the testbed: report</title>",
         "<style>body{font-family:sans-serif;max-width:1200px;margin:auto;padding:1em}"
         "table{border-collapse:collapse;margin:0.5em 0;font-size:90%}td,th{border:1px solid #999;padding:2px 6px;"
         "vertical-align:top}th{background:#eee}td.missed{background:#fdd}td.met{background:#dfd}"
         "pre{background:#f6f6f6;padding:0.5em;overflow-x:auto;font-size:80%}figure{display:inline-block;"
         "margin:0.5em}img{max-width:560px}</style></head><body>",
         "<h1>Papers against the testbed</h1>", "<p id='head'>%s</p>" % html.escape(head),
         "<p>All values in the ours column come from the runs made for this report; the paper column quotes the "
         "paper; (ours) / (assumed) / (fitted on ...) name what the paper does not give.</p>"]
    md = ["# Papers against the testbed", "", head, ""]
    for e in exps:
        res, figs, hashes, runs = collect(e)
        pid = "paper-%s" % e["paper"]
        status = "exit %d%s, wall time %.0f s" % (e["rc"], " (CRASHED: see the console output)" if e["crashed"] else
                                                  (" (a bar missed)" if e["rc"] == 1 else ""), e["wall_s"])
        h.append("<section id='%s' class='paper'><h2>Paper %s: %s</h2>" % (pid, e["paper"], html.escape(e["title"])))
        h.append("<p class='status'>%s; command: <code>%s</code></p>"
                 % (html.escape(status), html.escape(" ".join([os.path.relpath(e["cmd"][1], ROOT)] + e["cmd"][2:]))))
        md += ["## Paper %s: %s" % (e["paper"], e["title"]), "", status + "; command: `%s`" %
               " ".join([os.path.relpath(e["cmd"][1], ROOT)] + e["cmd"][2:]), ""]
        for n in res.get("notes", []):
            h.append("<p>%s</p>" % html.escape(n))
            md += [n, ""]
        for t in res["tables"]:
            h.append("<h3>%s</h3>" % html.escape(t["title"]))
            md += ["### " + t["title"], ""]
            if t.get("conditions"):
                h.append("<p class='conditions'>Conditions: %s</p>" % html.escape(t["conditions"]))
                md += ["Conditions: " + t["conditions"], ""]
            h.append("<table class='results'><tr>%s</tr>" % "".join("<th>%s</th>" % c for c in COLUMNS))
            md += ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
            for r in t["rows"]:
                v = str(r.get("verdict", ""))
                cls = "missed" if v.startswith(("missed", "DIFFERENT")) else ("met" if v.startswith(("met", "held", "same"))
                                                                              else "")
                h.append("<tr>%s</tr>" % "".join(
                    "<td%s>%s</td>" % (" class='%s'" % cls if c == "verdict" and cls else "", html.escape(cell(r.get(c))))
                    for c in COLUMNS))
                md.append("| " + " | ".join(md_cell(r.get(c)) for c in COLUMNS) + " |")
            h.append("</table>")
            md.append("")
        if figs:
            h.append("<h3>Figures</h3>")
            md += ["### Figures", ""]
            for path, cap in figs:
                with open(path, "rb") as f:
                    data = base64.b64encode(f.read()).decode()
                h.append("<figure><img src='data:image/png;base64,%s' alt='%s'><figcaption>%s</figcaption></figure>"
                         % (data, html.escape(cap, quote=True), html.escape(cap)))
                md += ["![%s](%s)" % (cap, os.path.relpath(path, out)), ""]
        h.append("<h3>Truth hashes</h3><table class='hashes'><tr><th>run</th><th>truth hash</th></tr>")
        md += ["### Truth hashes", "", "| run | truth hash |", "|---|---|"]
        for run, th in list(hashes.items()) + [(r, th) for r, th in runs if th not in hashes.values()]:
            h.append("<tr><td>%s</td><td><code>%s</code></td></tr>" % (html.escape(run), html.escape(cell(th))))
            md.append("| %s | `%s` |" % (md_cell(run), md_cell(th)))
        h.append("</table>")
        md.append("")
        if res.get("console_shown") or e["crashed"]:
            h.append("<h3>Console output</h3><pre>%s</pre>" % html.escape(e["console"][-20000:]))
            md += ["### Console output", "", "```", e["console"][-20000:].rstrip(), "```", ""]
        else:
            md += ["Console output: `%s`" % os.path.relpath(os.path.join(e["folder"], "console.txt"), out), ""]
        h.append("</section>")
    h.append("</body></html>")
    with open(os.path.join(out, "index.html"), "w") as f:
        f.write("\n".join(h))
    with open(os.path.join(out, "index.markdown"), "w") as f:
        f.write("\n".join(md) + "\n")


def main():
    ap = argparse.ArgumentParser(prog="report", description=__doc__.split("\n")[0],
                                 epilog="Writes runs/report-<time>/index.html and runs/report-<time>/index.markdown.")
    ap.add_argument("--quick", action="store_true", help="fewer seeds, the same tables (make report QUICK=1)")
    ap.add_argument("--papers", default=",".join(EXPERIMENTS), help="which papers, e.g. 001,004 (default all)")
    ap.add_argument("--out", default=None, help="report folder (default runs/report-<time>)")
    ap.add_argument("--jobs", type=int, default=2, help="experiments run at once (default 2)")
    a = ap.parse_args()
    if not 1 <= a.jobs <= 8:
        print("report: --jobs %d: must be 1..8" % a.jobs, file=sys.stderr)
        return 2
    papers = [p.strip() for p in a.papers.split(",") if p.strip()]
    bad = [p for p in papers if p not in EXPERIMENTS]
    if bad or not papers:
        print("report: --papers %s: unknown paper(s) %s; known: %s" % (a.papers, ",".join(bad) or "(none)",
                                                                      ",".join(EXPERIMENTS)), file=sys.stderr)
        return 2
    out = os.path.abspath(a.out or os.path.join(ROOT, "runs", "report-" + datetime.datetime.now().strftime(
        "%Y%m%d-%H%M%S")))
    os.makedirs(out, exist_ok=True)
    t0 = time.monotonic()
    # the slowest first, so the last one to end is not a long one started late
    order = sorted(papers, key=lambda p: -EXPECTED_S.get(p, 0))
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        done = dict(zip(order, pool.map(lambda p: run_experiment(p, a.quick, out), order)))
    exps = [done[p] for p in papers]
    write_report(out, exps, a.quick, time.monotonic() - t0)
    crashed = [e["paper"] for e in exps if e["crashed"]]
    print("report: %d paper(s) in %.0f s; %s" % (len(exps), time.monotonic() - t0,
                                                ("crashed: " + ", ".join(crashed)) if crashed else "every experiment ran"))
    print("report: %s" % os.path.join(out, "index.html"))
    print("report: %s" % os.path.join(out, "index.markdown"))
    return 1 if crashed else 0


if __name__ == "__main__":
    sys.exit(main())

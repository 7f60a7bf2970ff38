"""make report (issue 24): every paper's experiment into one self-contained page, checked in a real headless
Chromium: each table of the experiment's results.json is on the page with the five comparison columns, and
every figure loads."""
from itest import ROOT, HERE, RUNS, check, run, scn  # noqa: F401

import json
import os
import subprocess
import sys

REPORT = os.path.join(ROOT, "tools", "exp", "report.py")
COLUMNS = ["quantity", "paper", "ours", "conditions", "deviations", "verdict"]


PROBE = r"""
import json, sys
sys.path.insert(0, sys.argv[1])
from browser import browser
drv = browser()
try:
    drv.get("file://" + sys.argv[2])
    q = lambda js: drv.execute_script("return " + js)
    sec = "#paper-" + sys.argv[3]
    print(json.dumps({
        "titles": q("Array.from(document.querySelectorAll('%s h3')).map(e => e.textContent)" % sec),
        "heads": q("Array.from(document.querySelectorAll('%s table.results'))"
                   ".map(t => Array.from(t.rows[0].cells).map(c => c.textContent))" % sec),
        "rows": q("Array.from(document.querySelectorAll('%s table.results tr')).map(r => r.cells[0].textContent)" % sec),
        "text": q("document.querySelector('%s').textContent" % sec),
        "imgs": q("Array.from(document.images).map(i => [i.complete, i.naturalWidth])"),
        "sec_imgs": q("Array.from(document.querySelectorAll('%s img')).map(i => [i.complete, i.naturalWidth])" % sec),
        "head": q("document.getElementById('head').textContent"),
        "hashes": q("Array.from(document.querySelectorAll('%s table.hashes td code')).map(c => c.textContent)" % sec)}))
finally:
    drv.quit()
"""


def probe_page(page, paper):
    """Paper's section of the report page as a real headless Chromium has it (selenium lives in build/venv;
    this runner may be the system python): its table titles, header rows, first cells, text, images, the
    page's head and the section's truth hashes; None (a failed check) if Chromium could not open it."""
    venv_py = os.path.join(ROOT, "build", "venv", "bin", "python")
    p = subprocess.run([venv_py, "-c", PROBE, os.path.join(ROOT, "tools", "viewer"), page, paper],
                       capture_output=True, text=True, timeout=180)
    check(p.returncode == 0, "headless Chromium opened the page (exit %d) %s" % (p.returncode, p.stderr.strip()[-300:]))
    return json.loads(p.stdout.strip().splitlines()[-1]) if p.returncode == 0 else None


def test_report():
    """tools/exp/report.py --quick --papers 001: exit 0, index.html and index.markdown in the folder; in Chromium every
    table of 001's results.json is present with the columns paper / ours / conditions / deviations / verdict,
    the seven-row mean line is in it, every figure has loaded (naturalWidth > 0), the head names the commit;
    an unknown paper is refused with exit 2."""
    p = subprocess.run([sys.executable, REPORT, "--papers", "999"], capture_output=True, text=True, timeout=60)
    check(p.returncode == 2 and "unknown paper(s) 999" in p.stderr,
          "report --papers 999: exit %d, '%s'" % (p.returncode, p.stderr.strip()[:120]))
    out = os.path.join(RUNS, "report_quick")
    p = subprocess.run([sys.executable, REPORT, "--quick", "--papers", "001", "--out", out], capture_output=True,
                       text=True, timeout=900)
    check(p.returncode == 0 and "every experiment ran" in p.stdout,
          "report --quick --papers 001 exits 0 (%d): %s" % (p.returncode, (p.stdout + p.stderr).strip()[-300:]))
    page, md = os.path.join(out, "index.html"), os.path.join(out, "index.markdown")
    check(os.path.exists(page) and os.path.exists(md), "index.html and index.markdown written in %s" % out)
    res_path = os.path.join(out, "001", "results.json")
    if not os.path.exists(page) or not os.path.exists(res_path):
        return check(False, "001's results.json in the report folder")
    res = json.load(open(res_path))
    want_tables = [t["title"] for t in res["tables"]]
    check(len(want_tables) >= 3, "001 has its three tables (Table 1, E2, E1): %s" % want_tables)
    for line in open(md).read().splitlines():
        if line.startswith("!["):
            f = os.path.join(out, line[line.index("](") + 2:-1])
            check(os.path.exists(f), "index.markdown's figure %s exists" % os.path.relpath(f, out))
    d = probe_page(page, "001")
    if d is None:
        return
    for t in want_tables:
        check(t in d["titles"], "table '%s' is on the page" % t)
    check(len(d["heads"]) == len(want_tables) and all(h == COLUMNS for h in d["heads"]),
          "%d result tables, each with the columns %s: %s" % (len(want_tables), COLUMNS, d["heads"]))
    check("mean %l over T1-T7" in d["rows"] and "mean %theta over T1-T7" in d["rows"],
          "the mean lines over all seven rows are in the table (%d rows)" % len(d["rows"]))
    check(len(d["imgs"]) >= 2 and all(c and w > 0 for c, w in d["imgs"]),
          "every figure loaded (%d: %s)" % (len(d["imgs"]), d["imgs"]))
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
    check(commit and commit in d["head"], "the head names the commit %s: '%s'" % (commit[:12], d["head"][:100]))
    check(len(d["hashes"]) >= 8 and all(len(h) == 16 for h in d["hashes"]),
          "truth hashes of 001's runs listed (%d)" % len(d["hashes"]))


def test_report_results():
    """Every experiment writes its results.json: report --quick --papers 004,003 (the shortest two; 000-002 write
    theirs the same way, tools/exp/results.py): each paper's section holds its own tables (not the fallback of
    an experiment without results.json) with the five columns, its figures load in Chromium, its truth hashes are
    listed; the experiments ran two at once (--jobs 2) and the page keeps the papers' order."""
    out = os.path.join(RUNS, "report_results")
    p = subprocess.run([sys.executable, REPORT, "--quick", "--papers", "003,004", "--out", out, "--jobs", "2"],
                       capture_output=True, text=True, timeout=900)
    check(p.returncode == 0 and "every experiment ran" in p.stdout,
          "report --quick --papers 003,004 exits 0 (%d): %s" % (p.returncode, (p.stdout + p.stderr).strip()[-300:]))
    started = [line.split()[2] for line in p.stdout.splitlines() if " started: " in line]
    check(started == ["003:", "004:"], "the longer one (003) started first: %s" % started)
    page = os.path.join(out, "index.html")
    if not os.path.exists(page):
        return check(False, "index.html written in %s" % out)
    html_text = open(page).read()
    check(html_text.index("id='paper-003'") < html_text.index("id='paper-004'"), "the page keeps the papers' order")
    for paper, n_tables, n_figs in (("003", 2, 1), ("004", 2, 3)):
        folders = [os.path.join(out, paper)]
        res_path = os.path.join(folders[0], "results.json")
        check(os.path.exists(res_path), "%s wrote results.json" % paper)
        if not os.path.exists(res_path):
            continue
        res = json.load(open(res_path))
        titles = [t["title"] for t in res["tables"]]
        check(len(titles) >= n_tables and all(t["rows"] for t in res["tables"]),
              "%s: %d tables, each with rows: %s" % (paper, len(titles), titles))
        d = probe_page(page, paper)
        if d is None:
            continue
        check(all(t in d["titles"] for t in titles) and len(d["heads"]) == len(titles)
              and all(h == COLUMNS for h in d["heads"]),
              "%s: its %d tables on the page with the columns %s" % (paper, len(titles), COLUMNS))
        check("writes no results.json" not in d["text"], "%s: not the fallback of an experiment without results.json"
              % paper)
        check(len(d["sec_imgs"]) >= n_figs and all(c and w > 0 for c, w in d["sec_imgs"]),
              "%s: its figures loaded (%d: %s)" % (paper, len(d["sec_imgs"]), d["sec_imgs"]))
        check(len(d["hashes"]) >= 2 and all(len(h) == 16 for h in d["hashes"]),
              "%s: truth hashes of its runs listed (%d)" % (paper, len(d["hashes"])))


TESTS = [test_report, test_report_results]

if __name__ == "__main__":
    print("usage: it_report is a module of tests/integration/run_all.py: run_all.py test_report test_report_results")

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
    # the page in a real headless Chromium (selenium lives in build/venv; this runner may be the system python)
    probe = r"""
import json, sys
sys.path.insert(0, sys.argv[1])
from browser import browser
drv = browser()
try:
    drv.get("file://" + sys.argv[2])
    q = lambda js: drv.execute_script("return " + js)
    print(json.dumps({
        "titles": q("Array.from(document.querySelectorAll('#paper-001 h3')).map(e => e.textContent)"),
        "heads": q("Array.from(document.querySelectorAll('#paper-001 table.results'))"
                   ".map(t => Array.from(t.rows[0].cells).map(c => c.textContent))"),
        "rows": q("Array.from(document.querySelectorAll('#paper-001 table.results tr')).map(r => r.cells[0].textContent)"),
        "imgs": q("Array.from(document.images).map(i => [i.complete, i.naturalWidth])"),
        "head": q("document.getElementById('head').textContent"),
        "hashes": q("Array.from(document.querySelectorAll('#paper-001 table.hashes td code')).map(c => c.textContent)")}))
finally:
    drv.quit()
"""
    venv_py = os.path.join(ROOT, "build", "venv", "bin", "python")
    p = subprocess.run([venv_py, "-c", probe, os.path.join(ROOT, "tools", "viewer"), page], capture_output=True,
                       text=True, timeout=180)
    check(p.returncode == 0, "headless Chromium opened the page (exit %d) %s" % (p.returncode, p.stderr.strip()[-300:]))
    if p.returncode != 0:
        return
    d = json.loads(p.stdout.strip().splitlines()[-1])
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


TESTS = [test_report]

if __name__ == "__main__":
    print("usage: it_report is a module of tests/integration/run_all.py: run_all.py test_report")

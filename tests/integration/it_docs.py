"""The documents that list things are made from the sources, and every path a
document names exists."""
import os
import re
import shutil
import subprocess
import sys

from itest import ROOT, RUNS, check

GEN = os.path.join(ROOT, "tools", "docs", "gen_docs.py")
# a repository path in a document: a top folder of the tree, then a name
PATH_RE = re.compile(r"(?<![\w./-])((?:firmware|host|sim|tools|common|proto|boards|tests|scenarios|mk|lcmtypes|docs)"
                     r"/[\w./-]*[\w/])")


def missing_paths(doc_files):
    """Paths named in the documents that are not in the tree (doc:line: path).
    Patterns (a <placeholder>, a * or {a,b}, a prefix ending in _ or a
    range t1..t7) are not paths, nor the porting guide's example robot
    (myrobot: files the reader writes), and are skipped."""
    miss = []
    for f in doc_files:
        for n, line in enumerate(open(f, encoding="utf-8"), 1):
            for m in PATH_RE.finditer(line):
                p = m.group(1)
                nxt = line[m.end():m.end() + 1]
                # myrobot: the porting guide's example robot, files the reader writes
                if any(c in p for c in "<*{") or nxt in ("*", "<", "{") or p.endswith("_") or ".." in p \
                        or "myrobot" in p:
                    continue
                if not any(os.path.exists(os.path.join(base, p.rstrip("/")))
                           for base in (ROOT, os.path.dirname(f))):
                    miss.append("%s:%d: %s" % (os.path.relpath(f, ROOT), n, p))
    return miss


def test_docs_generated():
    """docs/scenario_keys.md is what the loader gives today (make docs); a stale copy is caught, naming the doc."""
    p = subprocess.run([sys.executable, GEN, "--check"], capture_output=True, text=True, timeout=120)
    check(p.returncode == 0, "gen_docs --check: the committed docs/scenario_keys.md is current (exit %d) %s"
          % (p.returncode, (p.stdout + p.stderr).strip()[-300:]))
    doc = open(os.path.join(ROOT, "docs/scenario_keys.md"), encoding="utf-8").read()
    # the limits come from the loader: tick_ms 1..100 default 10 (common/scenario_load.c)
    check(re.search(r"\| `tick_ms` \| integer \|  \| 1 \.\. 100 \| 10 \|", doc) is not None,
          "tick_ms is listed with the loader's limits 1 .. 100 and default 10")
    sections = re.findall(r"^## `([^`]+)`", doc, re.M)
    check(len(sections) >= 20 and "drill" in sections and "robots[]" in sections,
          "every section is listed (%d: %s ...)" % (len(sections), ", ".join(sections[:6])))
    # a stale copy fails: the generator run on a scratch tree whose doc lost a line
    scratch = os.path.join(RUNS, "docs-scratch")
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(os.path.join(scratch, "docs"))
    os.makedirs(os.path.join(scratch, "tools", "docs"))
    shutil.copy(GEN, os.path.join(scratch, "tools", "docs"))
    os.symlink(os.path.join(ROOT, "build"), os.path.join(scratch, "build"))
    for d in ("scenarios", "tests"):
        os.symlink(os.path.join(ROOT, d), os.path.join(scratch, d))
    with open(os.path.join(scratch, "docs/scenario_keys.md"), "w") as f:
        f.write(doc.replace("| `tick_ms` |", "| `tick_msec` |"))
    p = subprocess.run([sys.executable, os.path.join(scratch, "tools", "docs", "gen_docs.py"), "--check"],
                       capture_output=True, text=True, timeout=120)
    check(p.returncode == 1 and "docs/scenario_keys.md is stale" in p.stderr and "tick_ms" in p.stderr,
          "a stale doc fails the check naming it and the line (exit %d): %s" % (p.returncode, p.stderr.strip()[-160:]))


def test_docs_paths_exist():
    """Every repository path the README and docs/*.md name exists (a moved file breaks this test)."""
    docs = [os.path.join(ROOT, "README.md")] + sorted(
        os.path.join(ROOT, "docs", f) for f in os.listdir(os.path.join(ROOT, "docs")) if f.endswith(".md"))
    miss = missing_paths(docs)
    check(not miss, "every path named in %d documents exists: %s" % (len(docs), miss[:8] or "all found"))
    # the check itself finds a path that is not there
    probe = os.path.join(RUNS, "docs-probe.txt")
    with open(probe, "w") as f:
        f.write("see `firmware/port/robot_loop.c` and `firmware/shell/robot_loop.c`\n")
    got = missing_paths([probe])
    check(len(got) == 1 and got[0].endswith("firmware/port/robot_loop.c"),
          "a moved path is caught, the present one is not: %s" % got)


TESTS = [test_docs_generated, test_docs_paths_exist]

if __name__ == "__main__":
    print("usage: it_docs is a module of tests/integration/run_all.py: run_all.py " +
          " ".join(t.__name__ for t in TESTS))

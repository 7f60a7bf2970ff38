"""results: an experiment's comparison with its paper as data, for tools/exp/report.py.

    res = results.Results("001", "Kuppan Chetty et al., leader-follower with role switching")
    t = res.table("Table 1 (S001-T1..T7)", "the conditions every line shares")
    t.row("T1 %l", paper=2.4, ours=0.83, conditions="...", deviations="h = 100 mm (assumed)",
          verdict=results.at_most(0.83, 2.4))
    res.figure("e2_path.png", "S001-E2 paths (truth)")
    res.hash("T1", "d173309b4ff0af8d")
    res.write(out)          # out/results.json

Every table has the same five columns beside the quantity: paper / ours /
conditions / deviations / verdict. A paper value the paper does not give is
None (shown "-"), as is a verdict where the paper gives nothing to judge by
("not judged"). results.json is what the report reads; the experiment's own
printed lines stay its console output.
"""
import json
import os


def at_most(ours, paper, what="the paper's"):
    """Verdict of a figure where lower is better: ours at or below the paper's, or above it."""
    if ours is None or paper is None:
        return "not judged"
    return "met (<= %s)" % what if ours <= paper else "missed (> %s)" % what


class Table:
    def __init__(self, title, conditions):
        self.title, self.conditions, self.rows = title, conditions, []

    def row(self, quantity, paper, ours, conditions="", deviations="", verdict="not judged"):
        self.rows.append({"quantity": quantity, "paper": paper, "ours": ours, "conditions": conditions,
                          "deviations": deviations, "verdict": verdict})


class Results:
    def __init__(self, paper, title):
        self.paper, self.title = paper, title
        self.tables, self.figures, self.hashes, self.notes = [], [], [], []

    def table(self, title, conditions=""):
        t = Table(title, conditions)
        self.tables.append(t)
        return t

    def figure(self, name, caption):
        self.figures.append({"file": name, "caption": caption})

    def hash(self, run, truth_hash):
        self.hashes.append({"run": run, "truth_hash": truth_hash})

    def note(self, text):
        self.notes.append(text)

    def write(self, out):
        doc = {"paper": self.paper, "title": self.title, "notes": self.notes, "figures": self.figures,
               "truth_hashes": self.hashes,
               "tables": [{"title": t.title, "conditions": t.conditions, "rows": t.rows} for t in self.tables]}
        with open(os.path.join(out, "results.json"), "w") as f:
            json.dump(doc, f, indent=1)
        return os.path.join(out, "results.json")


if __name__ == "__main__":
    import sys
    if sys.argv[1:] in (["--help"], ["-h"]):
        print("usage: import results (a module of tools/exp: experiments write results.json for report.py)\n")
        print(__doc__)
        sys.exit(0)
    print("results: a module to import (tools/exp/results.py --help)", file=sys.stderr)
    sys.exit(2)

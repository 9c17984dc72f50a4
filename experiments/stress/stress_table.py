#!/usr/bin/env python3
"""The stress suite's table for docs/stress.md, from an ism_experiments run over the
manifest ism_stress wrote (docs/stress.md).

    python3 experiments/stress/stress_table.py RESULTS_DIR [COPIES_CSV]

prints a Markdown table, one line per mesh and copy with both methods side by side:
cells, symmetric stretch, ground-truth error (mean / max, % of the bounding-box
diagonal) and seconds, or the reason a map is missing or not certified; then one line
per method with its totals. Plain python3, no packages.
"""
import csv
import os
import re
import sys


def short(text, width=90):
    text = re.sub(r"\S*/meshes/", "", text).replace("|", "\\|")
    return text if len(text) <= width else text[: width - 1] + "…"


def fmt(text, digits=3):
    try:
        return "%.*g" % (digits, float(text))
    except ValueError:
        return ""


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


def main(argv):
    if len(argv) not in (2, 3) or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) == 2 else 2
    folder = argv[1]
    with open(os.path.join(folder, "results.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    seconds = {}
    with open(os.path.join(folder, "timings.csv"), newline="") as f:
        for r in csv.DictReader(f):
            if r["stage"] == "total":
                seconds[r["name"]] = float(r["seconds"])
    methods = sorted({r["method"] for r in rows})
    cases = {}
    for r in rows:
        case = r["name"][: -len(r["method"]) - 1]
        cases.setdefault(case, {})[r["method"]] = r
    head = "| mesh / copy | genus | faces A / B | features (+inserted) |"
    rule = "| --- | --- | --- | --- |"
    for m in methods:
        head += " %s cells | %s stretch | %s truth mean / max %% | %s s |" % (m, m, m, m)
        rule += " --- | --- | --- | --- |"
    print(head)
    print(rule)
    totals = {m: {"rows": 0, "certified": 0, "truth": []} for m in methods}
    for case, by in cases.items():
        first = next((r for r in by.values() if r["features"] != ""), next(iter(by.values())))
        features = first["features"] + (" (+%s)" % first["inserted_features"] if first["inserted_features"] not in ("", "0") else "")
        line = "| %s | %s | %s / %s | %s |" % (case, first["genus"], first["faces_a"], first["faces_b"], features)
        for m in methods:
            r = by.get(m)
            if r is None:
                line += " | | | |"
                continue
            totals[m]["rows"] += 1
            t = "%.0f" % seconds.get(r["name"], 0)
            if r["certified"] == "true":
                totals[m]["certified"] += 1
                if number(r["truth_mean"]) is not None:
                    totals[m]["truth"].append(number(r["truth_mean"]))
                line += " %s | %s | %s / %s | %s |" % (r["cells"], fmt(r["stretch_symmetric"]), fmt(r["truth_mean"]), fmt(r["truth_max"]), t)
            else:
                line += " %s | | | %s |" % (short(r["status"]), t)
        print(line)
    # Copies ism_stress could not make have no pair in the manifest: their reason here.
    if len(argv) == 3:
        with open(argv[2], newline="") as f:
            for c in csv.DictReader(f):
                if c["status"] != "ok":
                    print("| %s-%s | %s | %s / %s | | %s |" % (c["name"], c["copy"], c["genus_a"], c["faces_a"], c["faces_b"],
                                                          short("copy not made: " + c["status"])) + " |" * (4 * len(methods) - 1))
    print()
    for m in methods:
        tr = sorted(totals[m]["truth"])
        median = tr[len(tr) // 2] if tr else float("nan")
        print("- %s: %d of %d certified; median ground-truth mean error %.3g %%" % (m, totals[m]["certified"], totals[m]["rows"], median))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

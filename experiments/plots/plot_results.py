#!/usr/bin/env python3
"""Plots of an ism_experiments run (docs/experiments.md, "Plots").

    python3 experiments/plots/plot_results.py DIR

reads DIR/results.csv and DIR/timings.csv and writes, each 640 x 480 pixels, into
DIR/plots/:
  time_vs_faces.png   total seconds against faces of A + B, log-log, one series per method
  stretch.png         symmetric L2 stretch of every certified row, per method (log axis)
  landmark_error.png  held-out landmark error (mean and max, both directions, % of the
                      target's bounding-box diagonal) per method, rows with `heldout K`
  success_by_genus.png  fraction of rows certified, by genus and method
  truth_error.png     distance of every vertex's image from its true partner (mean and
                      max per row, % of the target's bounding-box diagonal) per method,
                      rows with `truth FILE` (the stress suite, docs/stress.md)
A plot with no rows to show says so in its middle. Matplotlib from Debian
(python3-matplotlib); the runner calls this script when it is installed.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SIZE = (6.4, 4.8)  # inches, at DPI: 640 x 480 pixels
DPI = 100
METADATA = {"Software": None}  # no version string: the bytes depend on the data


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


def save(figure, path):
    figure.savefig(path, dpi=DPI, metadata=METADATA)
    plt.close(figure)


def empty(axes, what):
    axes.text(0.5, 0.5, "no " + what, ha="center", va="center", transform=axes.transAxes)


def by_method(rows):
    methods = {}
    for row in rows:
        methods.setdefault(row["method"], []).append(row)
    return dict(sorted(methods.items()))


def time_vs_faces(rows, seconds, path):
    figure, axes = plt.subplots(figsize=SIZE)
    shown = False
    for method, group in by_method(rows).items():
        points = [(number(r["faces_a"]) + number(r["faces_b"]), seconds[r["name"]]) for r in group
                  if r["name"] in seconds and number(r["faces_a"]) and number(r["faces_b"])]
        if points:
            shown = True
            axes.loglog([p[0] for p in points], [p[1] for p in points], "o", label=method)
    axes.set_xlabel("faces of A + B")
    axes.set_ylabel("seconds (map, certify, measure)")
    axes.set_title("time against size")
    if shown:
        axes.legend()
    else:
        empty(axes, "timed rows")
    save(figure, path)


def strip(axes, groups, label):
    """One column of points per group, with its median as a bar."""
    names = list(groups)
    for i, name in enumerate(names):
        values = sorted(groups[name])
        axes.plot([i] * len(values), values, "o", alpha=0.7)
        median = values[len(values) // 2]
        axes.plot([i - 0.25, i + 0.25], [median, median], "k-")
    axes.set_xticks(range(len(names)))
    axes.set_xticklabels(names)
    axes.set_xlim(-0.5, len(names) - 0.5)
    axes.set_ylabel(label)


def stretch(rows, path):
    figure, axes = plt.subplots(figsize=SIZE)
    groups = {}
    for method, group in by_method(rows).items():
        values = [number(r["stretch_symmetric"]) for r in group if r["certified"] == "true"]
        values = [v for v in values if v is not None and v > 0]
        if values:
            groups[method] = values
    if groups:
        strip(axes, groups, "symmetric L2 stretch (1: isometry)")
        axes.set_yscale("log")
    else:
        empty(axes, "certified rows")
    axes.set_title("stretch by method")
    save(figure, path)


def error_strips(rows, path, columns, label, title, what):
    """Mean and max error per method; columns(kind) names a row's columns of that kind."""
    figure, axes = plt.subplots(figsize=SIZE)
    groups = {}
    for method, group in by_method(rows).items():
        for kind in ("mean", "max"):
            values = [number(r[c]) for r in group for c in columns(kind)]
            values = [v for v in values if v is not None]
            if values:
                groups["%s %s" % (method, kind)] = values
    if groups:
        strip(axes, groups, label)
    else:
        empty(axes, what)
    axes.set_title(title)
    save(figure, path)


def landmark_error(rows, path):
    error_strips(rows, path, lambda kind: ["heldout_%s_%s" % (kind, d) for d in ("ab", "ba")],
                 "held-out landmark error, % of the bounding-box diagonal", "feature alignment",
                 "rows with held-out landmarks")


def truth_error(rows, path):
    error_strips(rows, path, lambda kind: ["truth_" + kind],
                 "distance from the true partner, % of the bounding-box diagonal", "ground-truth error",
                 "rows with a ground truth")


def success_by_genus(rows, path):
    figure, axes = plt.subplots(figsize=SIZE)
    methods = by_method(rows)
    genera = sorted({int(r["genus"]) for r in rows if r["genus"] != ""})
    width = 0.8 / max(len(methods), 1)
    for k, (method, group) in enumerate(methods.items()):
        fractions = []
        for g in genera:
            of_genus = [r for r in group if r["genus"] != "" and int(r["genus"]) == g]
            fractions.append(sum(r["certified"] == "true" for r in of_genus) / len(of_genus) if of_genus else 0.0)
        axes.bar([i + k * width for i in range(len(genera))], fractions, width, label=method)
    if genera:
        axes.set_xticks([i + 0.4 - width / 2 for i in range(len(genera))])
        axes.set_xticklabels([str(g) for g in genera])
        axes.legend()
    else:
        empty(axes, "rows with a genus")
    axes.set_ylim(0, 1.05)
    axes.set_xlabel("genus")
    axes.set_ylabel("fraction certified")
    axes.set_title("success rate by genus")
    save(figure, path)


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) == 2 else 2
    folder = argv[1]
    try:
        with open(os.path.join(folder, "results.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        seconds = {}
        with open(os.path.join(folder, "timings.csv"), newline="") as f:
            for r in csv.DictReader(f):
                if r["stage"] == "total":
                    seconds[r["name"]] = float(r["seconds"])
    except (OSError, KeyError, ValueError) as e:
        print("error: %s: cannot read the results: %s" % (folder, e), file=sys.stderr)
        return 2
    out = os.path.join(folder, "plots")
    os.makedirs(out, exist_ok=True)
    time_vs_faces(rows, seconds, os.path.join(out, "time_vs_faces.png"))
    stretch(rows, os.path.join(out, "stretch.png"))
    landmark_error(rows, os.path.join(out, "landmark_error.png"))
    success_by_genus(rows, os.path.join(out, "success_by_genus.png"))
    truth_error(rows, os.path.join(out, "truth_error.png"))
    print("plots: wrote 5 plots in %s" % out, file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

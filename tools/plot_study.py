#!/usr/bin/python3
"""Plots a study's table (diagram_study's table.csv) as PNG and SVG.

A sweep: a metric against a factor, one line per value of a second factor, one panel per value
of a third (e.g. one line per surface, one panel per controller); a value of the line factor has
one colour in every panel, and the legend is drawn once, beside the panels:

  /usr/bin/python3 tools/plot_study.py TABLE.csv OUT --x airplane.VF0 --y DIST [--line runway.SURFACE] [--panel case]

A Monte Carlo study: histograms of metrics, one panel each:

  /usr/bin/python3 tools/plot_study.py TABLE.csv OUT --histogram DIST FDRMAX

writes OUT.png and OUT.svg. Columns are named as in the table's header, without the unit
("airplane.VF0" for "airplane.VF0 [kt]"). Runs without a value (failed, or a stop's metric
withheld because the run did not stop) are left out, and counted in the title.
"""
import argparse
import csv
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402


def read_table(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    names = [h.split(" [")[0] for h in header]
    units = {n: (h.split(" [", 1)[1][:-1] if " [" in h else "") for n, h in zip(names, header)}
    return names, units, [dict(zip(names, r)) for r in body]


def column(names, name):
    if name not in names:
        sys.exit(f"plot_study.py: no column '{name}' in the table (columns: {', '.join(names)})")
    return name


def label(name, units):
    return f"{name} [{units[name]}]" if units.get(name) else name


def number(text):
    return float(text) if text not in ("", None) else math.nan


def short(value):
    return pathlib.Path(value).stem if value.endswith(".json") else value


def line_colours(values):
    """One colour per value of the line factor, the same in every panel (tab10, tab20 past ten)."""
    cmap = plt.get_cmap("tab10" if len(values) <= 10 else "tab20")
    return {v: cmap(i % cmap.N) for i, v in enumerate(values)}


def sweep(args, names, units, rows):
    x, y = column(names, args.x), column(names, args.y)
    line = column(names, args.line) if args.line else None
    panel = column(names, args.panel) if args.panel else None
    panels = sorted({r[panel] for r in rows}, key=str) if panel else [None]
    # The line factor's values over the whole table, in the table's order: a value keeps its
    # colour from panel to panel, and the legend is drawn once, for the figure.
    lines = list(dict.fromkeys(r[line] for r in rows)) if line else [None]
    colours = line_colours(lines)
    fig, axes = plt.subplots(1, len(panels), figsize=(5 * len(panels), 4), sharey=True, squeeze=False)
    missing = 0
    for ax, p in zip(axes[0], panels):
        chosen = [r for r in rows if p is None or r[panel] == p]
        for value in lines:
            points = sorted((number(r[x]), number(r[y])) for r in chosen if line is None or r[line] == value)
            missing += sum(1 for _, v in points if math.isnan(v))
            points = [(a, b) for a, b in points if not math.isnan(b)]
            if points:
                ax.plot([a for a, _ in points], [b for _, b in points], marker="o", color=colours[value], gid=value)
        ax.set_xlabel(label(x, units))
        ax.set_title(short(p) if p is not None else "")
        ax.grid(True, alpha=0.3)
    axes[0][0].set_ylabel(label(y, units))
    fig.suptitle(f"{args.title or y}" + (f" ({missing} runs without a value left out)" if missing else ""))
    if line:
        handles = [Line2D([], [], color=colours[v], marker="o", label=short(v)) for v in lines]
        fig.legend(handles=handles, title=line, loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize="small")
    return fig


def histograms(args, names, units, rows):
    metrics = [column(names, m) for m in args.histogram]
    fig, axes = plt.subplots(1, len(metrics), figsize=(5 * len(metrics), 4), squeeze=False)
    for ax, m in zip(axes[0], metrics):
        values = [number(r[m]) for r in rows]
        kept = [v for v in values if not math.isnan(v)]
        ax.hist(kept, bins=args.bins)
        ax.set_xlabel(label(m, units))
        ax.set_ylabel("runs")
        ax.set_title(f"{len(kept)} runs" + (f", {len(values) - len(kept)} without a value" if len(kept) < len(values) else ""))
        ax.grid(True, alpha=0.3)
    if args.title:
        fig.suptitle(args.title)
    return fig


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("table")
    parser.add_argument("out", help="OUT: writes OUT.png and OUT.svg")
    parser.add_argument("--x")
    parser.add_argument("--y")
    parser.add_argument("--line")
    parser.add_argument("--panel")
    parser.add_argument("--histogram", nargs="+")
    parser.add_argument("--bins", type=int, default=30)
    parser.add_argument("--title")
    args = parser.parse_args()
    if bool(args.histogram) == bool(args.x or args.y):
        parser.error("give either --x and --y (a sweep) or --histogram (Monte Carlo)")
    if not args.histogram and not (args.x and args.y):
        parser.error("a sweep needs both --x and --y")
    names, units, rows = read_table(args.table)
    fig = histograms(args, names, units, rows) if args.histogram else sweep(args, names, units, rows)
    fig.tight_layout()
    for suffix in (".png", ".svg"):
        fig.savefig(args.out + suffix, dpi=110, bbox_inches="tight")  # the legend outside the panels
    print(f"wrote {args.out}.png and {args.out}.svg")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Draws the Bode plots of a frequency-response table written by diagram_linearize --bode:
magnitude (log-log) and phase against frequency, one line per output/input pair.

  /usr/bin/python3 tools/plot_bode.py bode.csv bode.png [bode.svg ...] [--title TEXT]
"""
import argparse
import csv
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("table", help="CSV from diagram_linearize --bode")
    p.add_argument("images", nargs="+", help="PNG or SVG files to write")
    p.add_argument("--title", default="frequency response of the linear model")
    args = p.parse_args()
    with open(args.table) as f:
        rows = list(csv.reader(f))
    if len(rows) < 2 or not rows[0] or not rows[0][0].startswith("frequency [Hz]") or len(rows[0]) % 2 != 1:
        sys.exit(f"plot_bode: {args.table} is not a diagram_linearize --bode table")
    header = rows[0]
    data = [[float(v) for v in r] for r in rows[1:]]
    frequency = [r[0] for r in data]
    fig, (magnitude, phase) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    for k in range(1, len(header), 2):
        label = header[k].replace(" magnitude", "")
        magnitude.loglog(frequency, [r[k] for r in data], label=label)
        # Unwrapped, so a lag past 180 degrees reads as one.
        unwrapped = np.degrees(np.unwrap(np.radians([r[k + 1] for r in data])))
        phase.semilogx(frequency, unwrapped, label=label)
    magnitude.set_ylabel("magnitude")
    phase.set_ylabel("phase [deg]")
    phase.set_xlabel("frequency [Hz]")
    magnitude.legend(fontsize=8)
    for axis in (magnitude, phase):
        axis.grid(True, which="both", alpha=0.3)
    fig.suptitle(args.title)
    fig.tight_layout()
    for image in args.images:
        if not image.endswith((".png", ".svg")):
            sys.exit(f"plot_bode: {image}: write .png or .svg")
        fig.savefig(image, dpi=120)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Plots the friction coefficient against the slip ratio from a diagram_run CSV (columns MU
and SR), e.g. the spin-up of cases/flywheel_spinup.json (the report's Figure 2B).

  build/diagram_run cases/flywheel_spinup.json --out out/spinup.csv
  tools/plot_mu_slip.py out/spinup.csv out/spinup.png [--title TEXT]
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv")
    p.add_argument("image", help="output file, .png or .svg")
    p.add_argument("--title", default="Friction coefficient against slip ratio")
    args = p.parse_args()
    with open(args.csv) as f:
        reader = csv.reader(f)
        header = [h.split(" [")[0] for h in next(reader)]
        rows = [list(map(float, r)) for r in reader]
    for name in ("MU", "SR"):
        if name not in header:
            sys.exit(f"plot_mu_slip: the CSV has no column {name}")
    mu = [r[header.index("MU")] for r in rows]
    sr = [r[header.index("SR")] for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(sr, mu, lw=1.2)
    ax.set_xlabel("slip ratio 1 - WW*RAPP/VF")
    ax.set_ylabel("friction coefficient MU")
    ax.set_xlim(-0.05, 1.05)
    ax.set_ylim(0, max(mu) * 1.1)
    ax.grid(True, alpha=0.3)
    ax.set_title(args.title)
    fig.tight_layout()
    fig.savefig(args.image, dpi=110)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Strip chart of a 6-degree F-111 stop (cases/f111_6dof/) with both braked channels: ground
speed with each main wheel's speed, both brake pressures, both main tires' drag and side
forces, the heading with the pilot's nose-wheel angle, and the lateral deviation, against time,
from a diagram_run CSV of a 6-degree case (its base.json records these signals).

  build/diagram_run cases/f111_6dof/split_dry_wet.json --out out/split.csv
  /usr/bin/python3 tools/plot_strip_chart_6dof.py out/split.csv out/split.png [out/split.svg] [--title TEXT]
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

KT = 1852.0 / 0.0254 / 3600.0  # in/s per kt
DEG = 57.29578
# (curves as (label, function of the columns), axis label)
PANELS = [
    ([("ground speed", lambda c, i: c["VF"][i] / KT),
      ("left wheel x rolling radius", lambda c, i: c["WWL"][i] * c["RURL"][i] / KT),
      ("right wheel x rolling radius", lambda c, i: c["WWR"][i] * c["RURR"][i] / KT)], "speed, kt"),
    ([("left", lambda c, i: c["PBL"][i]), ("right", lambda c, i: c["PBR"][i])], "brake pressure, psi"),
    ([("left", lambda c, i: c["FDRAGL"][i] / 1000), ("right", lambda c, i: c["FDRAGR"][i] / 1000)], "tire drag, 1000 lbf"),
    ([("left", lambda c, i: c["FYL"][i] / 1000), ("right", lambda c, i: c["FYR"][i] / 1000),
      ("nose", lambda c, i: c["FYN"][i] / 1000)], "side force (left +), 1000 lbf"),
    ([("heading (nose-left +)", lambda c, i: c["PSI"][i] * DEG),
      ("nose-wheel angle", lambda c, i: c["DNW"][i] * DEG)], "deg"),
    ([("CG from the centreline (left +)", lambda c, i: c["Y"][i] / 12)], "lateral deviation, ft"),
]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv")
    p.add_argument("outputs", nargs="+", help="image files (.png, .svg, .pdf)")
    p.add_argument("--title", default="F-111 6-degree system")
    args = p.parse_args()
    with open(args.csv, newline="") as f:
        rows = list(csv.reader(f))
    names = [h.split(" [")[0] for h in rows[0]]
    cols = {n: [float(r[k]) for r in rows[1:]] for k, n in enumerate(names)}
    needed = {"t", "VF", "WWL", "WWR", "RURL", "RURR", "PBL", "PBR", "FDRAGL", "FDRAGR", "FYL", "FYR", "FYN", "PSI", "DNW", "Y"}
    missing = sorted(needed - set(cols))
    if missing:
        sys.exit(f"{args.csv}: no column {', '.join(missing)} (record them: cases/f111_6dof/base.json records each)")
    t = cols["t"]
    fig, axes = plt.subplots(len(PANELS), 1, sharex=True, figsize=(9, 2.0 * len(PANELS)))
    for ax, (curves, label) in zip(axes, PANELS):
        for name, fn in curves:
            ax.plot(t, [fn(cols, i) for i in range(len(t))], linewidth=0.8, label=name)
        ax.set_ylabel(label)
        ax.grid(True, linewidth=0.3)
        if len(curves) > 1 or label == "lateral deviation, ft":
            ax.legend(fontsize=7, loc="best")
    axes[-1].set_xlabel("time, s")
    axes[0].set_title(args.title)
    fig.tight_layout()
    for out in args.outputs:
        fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Strip chart of a braking run in the manner of the report's Figure 67: wheel speed with
ground speed, slip ratio, brake pressure, brake torque, tire drag force and strut load against
time, from a diagram_run CSV (the F-111 flywheel cases record these signals); with the
3-degree cases' tire loads, pitch and gear walk below where the CSV has them. Each column is
converted from the unit its header gives (tools/run_csv.py), so a run recorded with
--record VF:kt plots as one recorded in in/s.

  build/diagram_run cases/f111/modulated.json --out out/f111.csv
  tools/plot_strip_chart.py out/f111.csv out/f111.png out/f111.svg [--title TEXT]
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import run_csv  # noqa: E402

# (columns, label, the unit plotted: each column is converted from the unit its header gives)
PANELS = [
    (("VF", "WWR"), "speed", "kt"),
    (("SR",), "slip ratio", "1"),
    (("PB",), "brake pressure", "psi"),
    (("TBT",), "brake torque", "kip*ft"),
    (("FDRAG",), "tire drag", "kip"),
    (("FVM",), "strut load", "kip"),
]
# Drawn too where the CSV has them (the 3-degree cases, cases/f111_3dof/): tire loads, pitch and
# gear walk; there the main strut's load is FSM.
EXTRA_PANELS = [
    (("FNN", "FNM"), "tire load", "kip"),
    (("DTH",), "pitch change", "deg"),
    (("XGM",), "gear walk", "in"),
]
LEGENDS = {"VF": "ground speed", "WWR": "wheel speed x rolling radius", "FNN": "nose", "FNM": "main"}


def parser():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv")
    p.add_argument("images", nargs="+", help="output files, .png and/or .svg")
    p.add_argument("--title", default="Braking run")
    return p


def figure(args):
    run = run_csv.read(args.csv)
    if "FVM" not in run and "FSM" in run:
        run.columns["FVM"], run.units["FVM"] = run.columns["FSM"], run.units["FSM"]
    for need in ("t", "VF", "WW", "RUR", "SR", "PB", "TBT", "FDRAG", "FVM"):
        if need not in run:
            sys.exit(f"plot_strip_chart: the CSV has no column {need}")
    # The wheel speed as a peripheral speed, WW*RUR, in the product of their units.
    run.columns["WWR"] = [w * r for w, r in zip(run.columns["WW"], run.columns["RUR"])]
    run.units["WWR"] = f"({run.unit('WW')})*({run.unit('RUR')})"
    panels = PANELS + [p for p in EXTRA_PANELS if all(n in run for n in p[0])]
    t = run.values("t", "s")
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 11 * len(panels) / len(PANELS)), sharex=True)
    for ax, (names, label, unit) in zip(axes, panels):
        for name, style in zip(names, ("-", "--")):
            ax.plot(t, run.values(name, unit), style, lw=0.9, label=LEGENDS.get(name))
        ax.set_ylabel(label if unit == "1" else f"{label} [{unit}]")
        ax.grid(True, alpha=0.3)
        if len(names) > 1:
            ax.legend(loc="upper right", fontsize=8)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(args.title)
    fig.tight_layout()
    return fig


def main():
    args = parser().parse_args()
    fig = figure(args)
    for image in args.images:
        fig.savefig(image, dpi=100)


if __name__ == "__main__":
    main()

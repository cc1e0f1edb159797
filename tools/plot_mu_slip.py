#!/usr/bin/python3
"""Plots the friction coefficient against the slip ratio from a diagram_run CSV (columns MU
and SR), e.g. the spin-up of cases/flywheel_spinup.json (the report's Figure 2B), the
trajectory coloured by time; with --static-speed, under it the runway's static mu-slip curve
at that ground speed and surface (the report's Figure 2 idea), computed by the runway diagram
itself: diagram_run runs cases/runway_mu_slip.json, the runway alone on a slip sweep.

  build/diagram_run cases/flywheel_spinup.json --out out/spinup.csv
  tools/plot_mu_slip.py out/spinup.csv out/spinup.png [--title TEXT]
      [--static-speed "100 kt" [--surface wet] [--set runway.PTIRE=150]... [--runner build/diagram_run]]
"""
import argparse
import pathlib
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.collections import LineCollection

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import run_csv  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
STATIC_CASE = ROOT / "cases" / "runway_mu_slip.json"


def static_curve(runner, speed, surface, sets):
    """The runway's MU against SR at ground speed `speed` ("100 kt") on `surface`, and its MUPK
    there, from a run of cases/runway_mu_slip.json."""
    with tempfile.TemporaryDirectory() as folder:
        out = pathlib.Path(folder) / "curve.csv"
        command = [str(runner), str(STATIC_CASE), "--set", f"sweep.VF0={speed}", "--out", str(out)]
        if surface:
            command += ["--set", f"runway.SURFACE={surface}"]
        for s in sets:
            command += ["--set", s if s.startswith("runway.") else f"runway.{s}"]
        result = subprocess.run(command, capture_output=True, text=True)
        if result.returncode != 0:
            sys.exit(f"plot_mu_slip: the static curve's run failed:\n{result.stderr}")
        curve = run_csv.read(out)
    return curve.values("SR", "1"), curve.values("MU", "1"), curve.values("MUPK", "1")[0]


def figure(args):
    run = run_csv.read(args.csv)
    for name in ("MU", "SR"):
        if name not in run:
            sys.exit(f"plot_mu_slip: the CSV has no column {name}")
    mu, sr = run.values("MU", "1"), run.values("SR", "1")
    t = run.values("t", "s")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    top = max(mu)
    if args.static_speed:
        curve_sr, curve_mu, peak = static_curve(args.runner, args.static_speed, args.surface, args.set)
        label = f"runway, static, at {args.static_speed}" + (f", {args.surface}" if args.surface else "")
        ax.plot(curve_sr, curve_mu, color="0.35", lw=1.6, ls="--", label=label, zorder=1)
        top = max(top, max(curve_mu))
    # The trajectory as segments coloured by the time at their start.
    points = list(zip(sr, mu))
    segments = LineCollection([points[i:i + 2] for i in range(len(points) - 1)], cmap="viridis", lw=1.4, zorder=2)
    segments.set_array(t[:-1])
    ax.add_collection(segments)
    fig.colorbar(segments, ax=ax, label="time [s]")
    ax.set_xlabel("slip ratio 1 - WW*RAPP/VF")
    ax.set_ylabel("friction coefficient MU")
    ax.set_xlim(-0.05, 1.05)
    ax.set_ylim(0, top * 1.1)
    ax.grid(True, alpha=0.3)
    if args.static_speed:
        ax.legend(loc="lower right", fontsize=8)
    ax.set_title(args.title)
    fig.tight_layout()
    return fig


def parser():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv")
    p.add_argument("image", help="output file, .png or .svg")
    p.add_argument("--title", default="Friction coefficient against slip ratio")
    p.add_argument("--static-speed", help='draw the runway\'s static curve at this ground speed, "100 kt" or 100[kt]')
    p.add_argument("--surface", help="the static curve's surface (dry, wet, flooded, snow, ice); default the diagram's")
    p.add_argument("--set", action="append", default=[], help="a runway parameter for the static curve, PTIRE=150")
    p.add_argument("--runner", default=str(ROOT / "build" / "diagram_run"), help="the diagram_run to compute it with")
    return p


def main():
    args = parser().parse_args()
    figure(args).savefig(args.image, dpi=110)


if __name__ == "__main__":
    main()

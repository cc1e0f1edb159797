#!/usr/bin/env python3
"""The 6-degree F-111 (cases/f111_6dof/) as one table: each controller on a symmetric dry, a
symmetric wet and a split dry/wet runway (left main dry; right main and nose wet), the pilot
holding the centreline: distance, efficiency (work and distance-equivalent), heading change,
lateral deviation, peak yaw rate, peak side and drag loads, pilot steering effort, left/right
pressure difference. Each value is the case's metric (cases/metrics/f111_6dof.json).

Usage: tools/dof6_table.py [--runner build/diagram_run] [--controllers a,b] [--jobs 2] [--t-end 150] [--keep DIR]

The strip chart of the split modulated stop:
  tools/dof6_table.py --keep out/dof6 &&
  /usr/bin/python3 tools/plot_strip_chart_6dof.py out/dof6/modulated_split.csv out/dof6/modulated_split.png
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import tempfile

CONTROLLERS = ["no_antiskid", "on_off_mechanical", "on_off_electrical", "modulated"]
RUNWAYS = {
    "dry": [],
    "wet": ["left.SURFACE=wet", "right.SURFACE=wet", "nose_runway.SURFACE=wet"],
    "split": ["right.SURFACE=wet", "nose_runway.SURFACE=wet"],
}
# (metric id, column heading, format)
COLUMNS = [("DIST", "dist ft", "8.0f"), ("EFF", "eff", "5.2f"), ("EFFD", "eff_d", "5.2f"),
           ("PSIMAX", "psi deg", "7.2f"), ("YMAX", "y ft", "6.1f"), ("RMAX", "r deg/s", "7.2f"),
           ("FYLMAX", "FyL", "6.0f"), ("FYRMAX", "FyR", "6.0f"), ("FYNMAX", "FyN", "6.0f"),
           ("FXLMAX", "FxL", "6.0f"), ("FXRMAX", "FxR", "6.0f"), ("DNWMAX", "nw deg", "6.2f"),
           ("DPBMAX", "dPB psi", "7.0f")]


def run(runner, controller, runway, folder, t_end):
    stem = os.path.join(folder, f"{controller}_{runway}")
    cmd = [runner, os.path.join("cases", "f111_6dof", f"{controller}.json"), "--out", stem + ".csv",
           "--summary", stem + ".json", "--t-end", t_end, "--allow-no-stop"]
    for s in RUNWAYS[runway]:
        cmd += ["--set", s]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed (exit {proc.returncode}):\n{proc.stderr}")
    with open(stem + ".json") as f:
        return json.load(f)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--runner", default="build/diagram_run")
    p.add_argument("--controllers", default=",".join(CONTROLLERS))
    p.add_argument("--jobs", type=int, default=2, help="runs at once (default 2)")
    p.add_argument("--t-end", default="150", help="the runs' end time, s (default 150: a wet stop without antiskid takes longer than the cases' 60 s)")
    p.add_argument("--keep", help="keep each run's CSV and summary in this folder (CONTROLLER_RUNWAY.csv)")
    args = p.parse_args()
    controllers = args.controllers.split(",")
    bad = [k for k in controllers if k not in CONTROLLERS]
    if bad:
        sys.exit(f"--controllers: {', '.join(bad)} not one of {', '.join(CONTROLLERS)}")
    runs = [(k, r) for r in RUNWAYS for k in controllers]
    with tempfile.TemporaryDirectory() as tmp:
        folder = args.keep or tmp
        os.makedirs(folder, exist_ok=True)
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            summaries = list(pool.map(lambda kr: run(args.runner, kr[0], kr[1], folder, args.t_end), runs))
    print(f"{'runway':6} {'controller':18} {'stop':>4} " + " ".join(f"{h:>{len(format(0.0, f))}}" for _, h, f in COLUMNS))
    for (k, r), s in zip(runs, summaries):
        m = s["metrics"]
        # a stop's metric is withheld (null) from a run that did not stop
        cells = [format(m[i]["value"], f) if m.get(i, {}).get("value") is not None else f"{'-':>{len(format(0.0, f))}}"
                 for i, _, f in COLUMNS]
        print(f"{r:6} {k:18} {'yes' if s['stop_reason'].startswith('stop condition') else 'NO':>4} " + " ".join(cells))


if __name__ == "__main__":
    main()

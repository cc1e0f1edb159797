#!/usr/bin/env python3
"""Antiskid analysis: the F-111 flywheel controllers on the runway surfaces, as one table.

Runs each case of cases/f111/<controller>.json with --set runway.SURFACE=<code> and
prints, per stop: whether it stopped, distance, the longest lock above the cut-off speed,
friction-work efficiency (the case's EFF metric), distance-equivalent efficiency, releases,
cycling frequency, peak brake pressure, peak drag load and the brake torque held on a locked wheel
(the largest once a lock is 0.5 s old, lbf*in; 0 when the antiskid releases every lock).

Distance-equivalent efficiency is the case's EFFD metric (cases/metrics/f111_flywheel.json
says how it is defined): the constant fraction of the runway's peak friction MUPK*FNM that, with
the airplane's other forces as in the run, gives the run's stopping distance.

Usage: tools/antiskid_table.py [--runner build/diagram_run] [--controllers a,b] [--surfaces dry,wet]
       [--json out.json] [--t-end 200] [--jobs 2] [--keep DIR] [--set NAME=VALUE]...

The main job, the four controllers on dry and wet with the strip chart of the modulated wet stop:
  tools/antiskid_table.py --surfaces dry,wet --keep out/antiskid &&
  /usr/bin/python3 tools/plot_strip_chart.py out/antiskid/modulated_wet.csv out/antiskid/modulated_wet.png
"""
import argparse
import concurrent.futures
import csv
import json
import os
import subprocess
import sys
import tempfile

SURFACES = {"dry": 1, "wet": 2, "flooded": 3, "snow": 4, "ice": 5}
CONTROLLERS = ["no_antiskid", "on_off_mechanical", "on_off_electrical", "modulated"]
KT = 1852.0 / 0.0254 / 3600.0  # in/s per kt
# A lock counts above this ground speed: above both controllers' active speeds (VACT 20.4 and 23.2 kt).
LOCK_CHECK_KT = 25.0
LOCK_SLIP = 0.9


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = [h.split(" [")[0] for h in rows[0]]
    cols = {n: [] for n in names}
    for row in rows[1:]:
        for n, v in zip(names, row):
            cols[n].append(float(v))
    return cols


def lock_spans(c):
    """Each lock (slip above LOCK_SLIP while the ground speed is above LOCK_CHECK_KT) as the index
    of its first sample and of the first sample after it (len of the run if it lasts to the end)."""
    spans, start = [], None
    for i, (sr, vf) in enumerate(zip(c["SR"], c["VF"])):
        locked = sr > LOCK_SLIP and vf > LOCK_CHECK_KT * KT
        if locked and start is None:
            start = i
        if not locked and start is not None:
            spans.append((start, i))
            start = None
    if start is not None:
        spans.append((start, len(c["t"])))
    return spans


def longest_lock(c):
    """The longest lock, s (to the first sample after it, or the run's end)."""
    t = c["t"]
    return max((t[min(end, len(t) - 1)] - t[start] for start, end in lock_spans(c)), default=0.0)


def held_brake(c):
    """The largest brake torque, lbf*in, once a lock is 0.5 s old: the antiskid must not hold a
    brake on a locked wheel (issue 16; on flooded the lock is hydroplaning, which the released
    wheel cannot overcome above the spin-up speed)."""
    t, tbt = c["t"], c["TBT"]
    return max([0.0] + [tbt[i] for start, end in lock_spans(c) for i in range(start, end) if t[i] > t[start] + 0.5])


def run(runner, controller, surface, out_csv, out_summary, extra=()):
    case = os.path.join("cases", "f111", f"{controller}.json")
    cmd = [runner, case, "--set", f"runway.SURFACE={SURFACES[surface]}", "--out", out_csv,
           "--summary", out_summary, *extra]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0 and not os.path.exists(out_summary):
        sys.exit(f"{' '.join(cmd)} failed (exit {proc.returncode}):\n{proc.stderr}")
    with open(out_summary) as f:
        summary = json.load(f)
    return summary, read_csv(out_csv)


def analyse(summary, c):
    m = summary["metrics"]
    value = lambda k: m[k]["value"] if k in m and m[k]["value"] is not None else float("nan")
    stopped = summary["stop_reason"].startswith("stop condition")
    return {
        "stopped": stopped,
        "distance_ft": (c["XF"][-1] - c["XF"][0]) / 12.0,
        "v_end_kt": c["VF"][-1] / KT,
        "t_s": c["t"][-1],
        "longest_lock_s": longest_lock(c),
        "held_brake_lbf_in": held_brake(c),
        "eff": value("EFF"),
        "eff_distance": value("EFFD"),  # withheld by the summary when the run did not stop
        "releases": value("CYCLES"),
        "cycling_hz": value("CYCFREQ"),
        "peak_pb_psi": max(c["PB"]),
        "peak_drag_lbf": max(c["FDRAG"]),
    }


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--runner", default="build/diagram_run")
    p.add_argument("--controllers", default=",".join(CONTROLLERS))
    p.add_argument("--surfaces", default=",".join(SURFACES))
    p.add_argument("--json", help="write the table as JSON to this file")
    p.add_argument("--jobs", type=int, default=2, help="runs at once (default 2)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="passed to every run as diagram_run's --set (e.g. airplane.VF0=100[kt] for another touchdown speed)")
    p.add_argument("--keep", help="keep each run's CSV and summary in this folder (CONTROLLER_SURFACE.csv)")
    p.add_argument("--t-end", default="200", help="the run's end time, s (default 200: the cases' 60 s cannot see a stop on flooded or ice, "
                   "where the mains' best friction of 0.18 on ice, NASA TR R-20, with 88.5 %% of the weight gives under 0.16 g, 45 s from 140 kt; "
                   "a locked wheel on flooded from 160 kt stops at 153 s)")
    args = p.parse_args()
    controllers = args.controllers.split(",")
    surfaces = args.surfaces.split(",")
    for name, allowed, what in ((controllers, CONTROLLERS, "--controllers"), (surfaces, SURFACES, "--surfaces")):
        bad = [n for n in name if n not in allowed]
        if bad:
            sys.exit(f"{what}: {', '.join(bad)} not one of {', '.join(allowed)}")
    runs = [(k, s) for s in surfaces for k in controllers]
    with tempfile.TemporaryDirectory() as tmp:
        folder = args.keep or tmp
        os.makedirs(folder, exist_ok=True)

        def one(run_id):
            k, s = run_id
            csv_path, sum_path = os.path.join(folder, f"{k}_{s}.csv"), os.path.join(folder, f"{k}_{s}.json")
            sets = [a for v in args.set for a in ("--set", v)]
            summary, c = run(args.runner, k, s, csv_path, sum_path, ("--t-end", args.t_end, *sets))
            return analyse(summary, c)

        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            results = {f"{k}:{s}": r for (k, s), r in zip(runs, pool.map(one, runs))}
    head = f"{'surface':8} {'controller':18} {'stop':>4} {'dist ft':>8} {'v_end kt':>8} {'lock s':>6} {'eff':>5} {'eff_d':>5} {'rel':>5} {'Hz':>5} {'PBmax':>6} {'Fdrag':>6} {'held':>6}"
    print(head)
    for s in surfaces:
        for k in controllers:
            r = results[f"{k}:{s}"]
            print(f"{s:8} {k:18} {'yes' if r['stopped'] else 'NO':>4} {r['distance_ft']:8.0f} {r['v_end_kt']:8.1f} "
                  f"{r['longest_lock_s']:6.2f} {r['eff']:5.2f} {r['eff_distance']:5.2f} {r['releases']:5.0f} "
                  f"{r['cycling_hz']:5.2f} {r['peak_pb_psi']:6.0f} {r['peak_drag_lbf']:6.0f} {r['held_brake_lbf_in']:6.0f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=1)


if __name__ == "__main__":
    main()

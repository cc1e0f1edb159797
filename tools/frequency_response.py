#!/usr/bin/python3
"""Frequency response of one signal of a case to a sinusoidal input, by simulation.

For each frequency, runs diagram_run on the case with the frequency parameter set, drops the
start transient, fits mean + amplitude*sin(w*t + phase) to the input and the output by least
squares, and prints the amplitude ratio (also normalized to the first frequency's) and the
phase of the output against the input.

Example (the brake's torque response to pressure, report §II.4.A):
  tools/frequency_response.py cases/brake_bench.json --input PB --output TBT \\
      --frequency-parameter drive.FP --frequencies 10 100 1000
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tempfile

import numpy as np


def fit(t, y, omega):
    """Amplitude, phase, and the RMS of what the sinusoid leaves unexplained."""
    a = np.column_stack([np.ones_like(t), np.sin(omega * t), np.cos(omega * t)])
    c, *_ = np.linalg.lstsq(a, y, rcond=None)
    residual = float(np.sqrt(np.mean((a @ c - y) ** 2)))
    return math.hypot(c[1], c[2]), math.atan2(c[2], c[1]), residual, abs(c[0])


def column(rows, header, name):
    for i, h in enumerate(header):
        if h.split(" [")[0] == name:
            return np.array([float(r[i]) for r in rows])
    sys.exit(f"frequency_response: signal {name} is not recorded by the case")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("case")
    p.add_argument("--input", required=True, help="the sinusoidal input signal")
    p.add_argument("--output", required=True, help="the response signal")
    p.add_argument("--frequency-parameter", required=True, help="parameter holding the frequency in cps")
    p.add_argument("--frequencies", type=float, nargs="+", required=True, help="cps")
    p.add_argument("--settle", type=float, default=0.9, help="transient to drop, s (default 0.9)")
    p.add_argument("--periods", type=int, default=20, help="periods to fit (default 20)")
    p.add_argument("--set", action="append", default=[], help="passed on to diagram_run")
    p.add_argument("--diagram-run", default=os.path.join(os.path.dirname(__file__), "..", "build", "diagram_run"))
    args = p.parse_args()
    first = None
    print(f"{'cps':>8} {'|out/in|':>12} {'normalized':>11} {'phase deg':>10}")
    for f in args.frequencies:
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "run.csv")
            t_end = args.settle + args.periods / f
            cmd = [args.diagram_run, args.case, "--set", f"{args.frequency_parameter}={f}",
                   "--t-end", repr(t_end), "--interval", repr(0.02 / f), "--out", out]
            for s in args.set:
                cmd += ["--set", s]
            done = subprocess.run(cmd, capture_output=True, text=True)
            if done.returncode != 0:
                sys.exit(done.stderr.strip())
            with open(out) as fh:
                reader = csv.reader(fh)
                header = next(reader)
                rows = list(reader)
        t = column(rows, header, "t")
        keep = t >= args.settle
        w = 2 * math.pi * f
        a_in, p_in, _, _ = fit(t[keep], column(rows, header, args.input)[keep], w)
        a_out, p_out, residual, mean = fit(t[keep], column(rows, header, args.output)[keep], w)
        # An output that does not follow the input (a stuck piston, a saturated valve) gives a
        # tiny amplitude and a meaningless phase: say so rather than print them as a response.
        if a_out <= 1e-9 * max(mean, a_in) or residual > a_out:
            print(f"frequency_response: at {f:g} cps {args.output} does not follow {args.input}: amplitude "
                  f"{a_out:.3g} about a mean of {mean:.3g}, {residual:.3g} RMS not sinusoidal at that "
                  "frequency; its ratio and phase below mean nothing", file=sys.stderr)
        ratio = a_out / a_in
        first = first or ratio
        phase = math.degrees(math.remainder(p_out - p_in, 2 * math.pi))
        normalized = ratio / first if first else float("nan")
        print(f"{f:8g} {ratio:12.5g} {normalized:11.4f} {phase:10.2f}")


if __name__ == "__main__":
    main()

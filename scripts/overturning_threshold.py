#!/usr/bin/env python3
"""Quasi-static overturning threshold of the single car with its real suspension.

The section accelerates laterally (+Y) on a slow ramp (default 0.05 g/s, from rest, no baseline
correction: the record is the motion); the threshold is the section acceleration a/g at which the
rail normal forces of the four left wheels have all fallen to zero (the car has tipped onto its
right wheels). Each variant is the same run with `--set` overrides.

Usage:
  python3 scripts/overturning_threshold.py [--binary build/quakerail] [--rate-g-per-s 0.05]
      [--variant NAME KEY=VALUE ...]...
Without --variant it reports the reference car alone. Prints one line per variant and a JSON
summary on the last line.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BASE_CASE = os.path.join(ROOT, "cases", "single_car_sine_0p5Hz_520mm.yaml")


def ramp_case(folder, rate, t_end):
    with open(os.path.join(folder, "ramp.csv"), "w") as f:
        f.write("time,acc (g)\n")
        n = int(round(t_end / 0.01))
        for i in range(n + 1):
            f.write(f"{i * 0.01:.2f},{rate * i * 0.01:.6f}\n")
    return [
        "excitation.sine.amplitude_mm=0",
        f"time.end_s={t_end}",
        "excitation.records=[{file: " + os.path.join(folder, "ramp.csv") + ", unit: g, axis: y, baseline: none}]",
    ]


def threshold(binary, rate, overrides, folder):
    out = os.path.join(folder, "run")
    t_end = 1.0 / rate  # up to 1 g
    cmd = [binary, "run", BASE_CASE, "-o", out]
    for o in ramp_case(folder, rate, t_end) + ["derailment.lateral_limit_mm=1000000", "derailment.drop_limit_mm=1000000"] + overrides:
        cmd += ["--set", o]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode not in (0, 1):
        raise SystemExit(f"run failed ({r.returncode}): {' '.join(cmd)}\n{r.stderr}")
    with open(os.path.join(out, "timeseries.csv")) as f:
        rows = csv.reader(f)
        head = next(rows)
        left = [i for i, h in enumerate(head) if h.endswith(".left.rail_normal_N")]
        t_col = head.index("t_s")
        for row in rows:
            if sum(float(row[i]) for i in left) <= 0.0:
                return rate * float(row[t_col])
    return float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "quakerail"))
    ap.add_argument("--rate-g-per-s", type=float, default=0.05)
    ap.add_argument("--variant", nargs="+", action="append", metavar=("NAME", "KEY=VALUE"), default=[])
    a = ap.parse_args()
    variants = a.variant or [["reference"]]
    result = {}
    for v in variants:
        with tempfile.TemporaryDirectory() as d:
            result[v[0]] = threshold(a.binary, a.rate_g_per_s, v[1:], d)
        print(f"{v[0]}: a/g = {result[v[0]]:.3f}", flush=True)
    print(json.dumps(result))


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Cost summary of a finished sweep: runs, run time, and what the paper's stepping would cost.

Usage: python3 scripts/study_report.py OUTDIR

Reads OUTDIR/runs.jsonl and OUTDIR/limits.json (written by `quakerail sweep`) and prints, per
excitation case and in total: tasks, runs made, the sum of the runs' wall times, and the runs
the paper's procedure (raise the amplitude from `from_mm` in resolution steps until the first
derailment) would need for the same limits; the stepping time is estimated with each task's own
mean wall time per run (a lower bound: the skipped low amplitudes are the calm, full-length runs).
"""
import collections
import json
import os
import sys


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    with open(os.path.join(out, "limits.json")) as f:
        limits = json.load(f)
    wall = collections.defaultdict(float)
    count = collections.defaultdict(int)
    with open(os.path.join(out, "runs.jsonl")) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            try:
                r = json.loads(line)
            except json.JSONDecodeError:
                continue  # a torn last line
            key = (r["case"], round(r["frequency_hz"], 9))
            wall[key] += r.get("wall_time_s", 0.0)
            count[key] += 1
    step = limits["resolution_mm"]
    start = limits["from_mm"]
    rows = collections.defaultdict(lambda: [0, 0, 0.0, 0, 0.0])  # tasks, runs, wall, stepping runs, stepping wall
    for t in limits["tasks"]:
        key = (t["case"], round(t["frequency_hz"], 9))
        first = t.get("first_derailing_amplitude_mm")
        if not t.get("complete") or first is None or key not in count:
            continue
        n_step = int(round((first - start) / step)) + 1
        per_run = wall[key] / count[key]
        for case in (t["case"], "all"):
            row = rows[case]
            row[0] += 1
            row[1] += count[key]
            row[2] += wall[key]
            row[3] += n_step
            row[4] += n_step * per_run
    print(f"{'case':16} {'tasks':>5} {'runs':>6} {'run time [s]':>12} {'stepping runs':>13} "
          f"{'stepping time [s]':>17} {'fewer runs':>10}")
    for case in sorted(k for k in rows if k != "all") + ["all"]:
        t, n, w, ns, ws = rows[case]
        print(f"{case:16} {t:5d} {n:6d} {w:12.0f} {ns:13d} {ws:17.0f} {ns / max(n, 1):9.1f}x")


if __name__ == "__main__":
    main()
